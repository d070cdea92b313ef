#include <gtest/gtest.h>

#include <algorithm>

#include "trot/framework/pipeline.hpp"

namespace {
struct A {
  TROT_REPRESENTATION(TestA);
  int value = 0;
};
struct B {
  TROT_REPRESENTATION(TestB);
  int value = 0;
};
struct C {
  TROT_REPRESENTATION(TestC);
  int value = 0;
};
struct Input {
  TROT_REPRESENTATION(TestInput);
  int value = 0;
};

// A module described by data, so each test can state its declarations in one line.
class FakeModule final : public trot::Module {
 public:
  using Declare = void (*)(trot::Declarations&);
  FakeModule(std::string name, Declare declarations, std::vector<std::string>* trace)
      : name_(std::move(name)), declare_(declarations), trace_(trace) {}
  std::string_view name() const override { return name_; }
  void declare(trot::Declarations& d) const override { declare_(d); }
  void run(const trot::ModuleContext&) override {
    if (trace_ != nullptr) trace_->push_back(name_);
  }

 private:
  std::string name_;
  Declare declare_;
  std::vector<std::string>* trace_;
};

trot::ModuleEntry entry(const std::string& name, FakeModule::Declare declare,
                        std::vector<std::string>* trace = nullptr) {
  return {std::make_unique<FakeModule>(name, declare, trace), 0};
}

trot::Declarations inputs() {
  trot::Declarations d;
  d.writes<Input>();
  return d;
}

class CountingClock final : public trot::hal::Clock {
 public:
  trot::hal::TimeNs now() const override { return 0; }
  trot::hal::TimeNs costNow() const override { return t_ += 10; }

 private:
  mutable trot::hal::TimeNs t_ = 0;
};
}  // namespace

TEST(PipelineOrder, WritersRunBeforeReadersWhateverTheListOrder) {
  std::vector<trot::ModuleEntry> modules;
  modules.push_back(entry("UsesB", [](trot::Declarations& d) { d.reads<B>().writes<C>(); }));
  modules.push_back(entry("UsesA", [](trot::Declarations& d) { d.reads<A>().writes<B>(); }));
  modules.push_back(entry("MakesA", [](trot::Declarations& d) { d.reads<Input>().writes<A>(); }));
  trot::Pipeline pipeline("test", std::move(modules), inputs(), 1000);
  EXPECT_EQ(pipeline.orderedNames(), (std::vector<std::string>{"MakesA", "UsesA", "UsesB"}));
}

TEST(PipelineOrder, TheOrderComesFromTheDeclarationsAloneNotFromTheList) {
  // Every permutation of the same four modules gives the same order: writers first, and modules
  // that do not depend on each other by name.
  const std::vector<std::pair<std::string, FakeModule::Declare>> declared = {
      {"Zeta", [](trot::Declarations& d) { d.reads<Input>().writes<A>(); }},
      {"Alpha", [](trot::Declarations& d) { d.reads<A>().writes<B>(); }},
      {"Beta", [](trot::Declarations& d) { d.reads<Input>().writes<C>(); }},
      {"Gamma", [](trot::Declarations& d) { d.reads<B>().reads<C>(); }},
  };
  std::vector<std::size_t> permutation = {0, 1, 2, 3};
  int permutations = 0;
  do {
    std::vector<trot::ModuleEntry> modules;
    for (std::size_t i : permutation) modules.push_back(entry(declared[i].first, declared[i].second));
    trot::Pipeline pipeline("test", std::move(modules), inputs(), 1000);
    EXPECT_EQ(pipeline.orderedNames(), (std::vector<std::string>{"Beta", "Zeta", "Alpha", "Gamma"}));
    ++permutations;
  } while (std::next_permutation(permutation.begin(), permutation.end()));
  EXPECT_EQ(permutations, 24);
}

TEST(PipelineOrder, AnOptionalReadOrdersAfterItsWriterAndIsAbsentWithoutOne) {
  struct Reader final : trot::Module {
    std::string_view name() const override { return "AReader"; }
    void declare(trot::Declarations& d) const override {
      d.reads<Input>().readsIfWritten<A>().readsIfWritten<C>().writes<B>();
    }
    void run(const trot::ModuleContext& context) override {
      const A* a = context.readIfPresent<A>();
      sawA = a != nullptr ? a->value : -1;
      sawC = context.readIfPresent<C>() != nullptr;
    }
    int sawA = 0;
    bool sawC = true;
  };
  struct Writer final : trot::Module {
    std::string_view name() const override { return "ZWriter"; }
    void declare(trot::Declarations& d) const override { d.writes<A>(); }
    void run(const trot::ModuleContext& context) override { context.write<A>().value = 42; }
  };
  std::vector<trot::ModuleEntry> modules;
  auto reader = std::make_unique<Reader>();
  Reader* seen = reader.get();
  modules.push_back({std::move(reader), 0});
  modules.push_back({std::make_unique<Writer>(), 0});
  trot::Pipeline pipeline("test", std::move(modules), inputs(), 1000);
  // By name AReader would run first; its optional read of A puts it after A's writer.
  EXPECT_EQ(pipeline.orderedNames(), (std::vector<std::string>{"ZWriter", "AReader"}));
  pipeline.start();
  CountingClock clock;
  pipeline.run(clock.costNow(), clock);
  EXPECT_EQ(seen->sawA, 42);
  EXPECT_FALSE(seen->sawC);  // nobody writes C: the reader goes without it, and nothing fails
  EXPECT_FALSE(pipeline.blackboard().has<C>());
}

TEST(PipelineOrder, RunsModulesInDerivedOrderAndTimesEachStage) {
  std::vector<std::string> trace;
  std::vector<trot::ModuleEntry> modules;
  modules.push_back(entry(
      "Second", [](trot::Declarations& d) { d.reads<A>().writes<B>(); }, &trace));
  modules.push_back(entry(
      "First", [](trot::Declarations& d) { d.writes<A>(); }, &trace));
  trot::Pipeline pipeline("test", std::move(modules), inputs(), 1000);
  pipeline.start();
  CountingClock clock;
  pipeline.run(clock.costNow(), clock);
  EXPECT_EQ(trace, (std::vector<std::string>{"First", "Second"}));
  for (const auto& stage : pipeline.stages()) EXPECT_EQ(stage.runs, 1U);
}

TEST(PipelineOrder, CycleIsAnErrorNamingTheModulesInvolved) {
  std::vector<trot::ModuleEntry> modules;
  modules.push_back(entry("Bystander", [](trot::Declarations& d) { d.reads<Input>().writes<C>(); }));
  modules.push_back(entry("Alpha", [](trot::Declarations& d) { d.reads<B>().writes<A>(); }));
  modules.push_back(entry("Beta", [](trot::Declarations& d) { d.reads<A>().writes<B>(); }));
  try {
    trot::Pipeline pipeline("test", std::move(modules), inputs(), 1000);
    FAIL() << "a cycle must not be accepted";
  } catch (const trot::OrderError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("cycle"), std::string::npos) << message;
    EXPECT_NE(message.find("Alpha"), std::string::npos) << message;
    EXPECT_NE(message.find("Beta"), std::string::npos) << message;
    EXPECT_EQ(message.find("Bystander"), std::string::npos) << message;
  }
}

TEST(PipelineOrder, ThreeModuleCycleIsReportedAsAChain) {
  std::vector<trot::ModuleEntry> modules;
  modules.push_back(entry("X", [](trot::Declarations& d) { d.reads<C>().writes<A>(); }));
  modules.push_back(entry("Y", [](trot::Declarations& d) { d.reads<A>().writes<B>(); }));
  modules.push_back(entry("Z", [](trot::Declarations& d) { d.reads<B>().writes<C>(); }));
  try {
    trot::Pipeline pipeline("test", std::move(modules), inputs(), 1000);
    FAIL();
  } catch (const trot::OrderError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("X -> Y -> Z -> X"), std::string::npos) << message;
  }
}

TEST(PipelineOrder, TwoWritersOfOneRepresentationAreRefused) {
  std::vector<trot::ModuleEntry> modules;
  modules.push_back(entry("One", [](trot::Declarations& d) { d.writes<A>(); }));
  modules.push_back(entry("Two", [](trot::Declarations& d) { d.writes<A>(); }));
  EXPECT_THROW(
      {
        try {
          trot::Pipeline pipeline("test", std::move(modules), inputs(), 1000);
        } catch (const trot::OrderError& e) {
          EXPECT_NE(std::string(e.what()).find("One and Two both write TestA"), std::string::npos) << e.what();
          throw;
        }
      },
      trot::OrderError);
}

TEST(PipelineOrder, ReadingWhatNobodyWritesIsRefused) {
  std::vector<trot::ModuleEntry> modules;
  modules.push_back(entry("Orphan", [](trot::Declarations& d) { d.reads<C>().writes<A>(); }));
  try {
    trot::Pipeline pipeline("test", std::move(modules), inputs(), 1000);
    FAIL();
  } catch (const trot::OrderError& e) {
    EXPECT_NE(std::string(e.what()).find("Orphan reads TestC"), std::string::npos) << e.what();
  }
}

TEST(PipelineOrder, UndeclaredAccessIsCaughtAtRunTime) {
  class Sneaky final : public trot::Module {
   public:
    std::string_view name() const override { return "Sneaky"; }
    void declare(trot::Declarations& d) const override { d.reads<Input>().writes<A>(); }
    void run(const trot::ModuleContext& context) override { context.write<B>().value = 1; }
  };
  std::vector<trot::ModuleEntry> modules;
  modules.push_back({std::make_unique<Sneaky>(), 0});
  modules.push_back(entry("MakesB", [](trot::Declarations& d) { d.writes<B>(); }));
  trot::Pipeline pipeline("test", std::move(modules), inputs(), 1000);
  pipeline.start();
  CountingClock clock;
  EXPECT_THROW(pipeline.run(0, clock), std::logic_error);
}

TEST(PipelineOrder, OverrunsAndSlipsAreCountedPerStage) {
  // Each costNow() call advances 10 ns; budgets of 5 ns make every stage overrun, and the second
  // stage starts after the first one's budget so it has slipped.
  std::vector<trot::ModuleEntry> modules;
  modules.push_back({std::make_unique<FakeModule>(
                         "First", [](trot::Declarations& d) { d.writes<A>(); }, nullptr),
                     5});
  modules.push_back({std::make_unique<FakeModule>(
                         "Second", [](trot::Declarations& d) { d.reads<A>(); }, nullptr),
                     5});
  trot::Pipeline pipeline("test", std::move(modules), inputs(), 10);
  pipeline.start();
  CountingClock clock;
  for (int i = 0; i < 3; ++i) pipeline.run(clock.costNow(), clock);
  EXPECT_EQ(pipeline.stages()[0].overruns, 3U);
  EXPECT_EQ(pipeline.stages()[1].overruns, 3U);
  EXPECT_EQ(pipeline.stages()[0].slips, 3U);
  EXPECT_EQ(pipeline.stages()[1].slips, 3U);
}
