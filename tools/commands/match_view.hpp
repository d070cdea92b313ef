#pragma once
// What watches a `trot match` from the match thread after every step: the feedback on hot edits
// and, with --view, the live view (its probes on the in-process robots, the truth it is shown
// once per cognition frame, and its controls, which then pace the match).
#include <cstdint>
#include <memory>
#include <vector>

#include "match_feedback.hpp"
#include "match_loop.hpp"
#include "match_options.hpp"
#include "match_setup.hpp"
#include "trot/firmware/view_probe.hpp"
#include "trot/view/live_source.hpp"
#include "trot/view/server.hpp"

namespace trot::tools {

class MatchView final : public StepObserver {
 public:
  // Starts the server when o.view names an address; throws std::runtime_error when it cannot.
  MatchView(Match& match, const Config& config, const MatchOptions& o);
  ~MatchView() override;
  MatchView(const MatchView&) = delete;
  MatchView& operator=(const MatchView&) = delete;

  bool stepped(double simTime, std::uint64_t step) override;
  // The match is over: a waiting control lets go; the page keeps being served for `holdS`.
  void finish(double holdS);

 private:
  void publishTruth(double simTime);

  Match& match_;
  const std::uint64_t stepsPerFrame_;
  ReloadFeedback feedback_;
  std::vector<std::unique_ptr<firmware::ViewProbe>> probes_;
  std::unique_ptr<view::LiveSource> source_;
  std::unique_ptr<view::ViewServer> server_;
  view::FieldTruth truth_;
};

}  // namespace trot::tools
