#include "trot/sim/sim_backend.hpp"

#include <algorithm>
#include <cmath>

namespace trot::sim {
namespace {
// The scene as robot `viewer` sees it. Built per thread rather than in the shared World
// (World::scene), so that the robots of a match can render on parallel threads.
const Scene& sceneFor(const World& world, int viewer) {
  thread_local Scene scene;
  scene.ballX = world.ballX();
  scene.ballY = world.ballY();
  scene.skipRobot = viewer;
  for (std::size_t i = 0; i < scene.robots.size(); ++i) {
    if (static_cast<int>(i) >= world.robotCount()) {
      scene.robots[i].present = false;
      continue;
    }
    const SimRobot& r = world.robot(static_cast<int>(i));
    scene.robots[i] = SceneRobot{r.x, r.y, r.theta, r.team, !r.removed};
  }
  return scene;
}
}  // namespace

SimBackend::SimBackend(const hal::BackendOptions& options, const FieldModel& field)
    : PacedBackend(options),
      ownWorld_(std::make_unique<World>(field, WorldOptions{}, options.seed)),
      world_(ownWorld_.get()),
      robot_(
          ownWorld_->addRobot(options.team % 2 == 0 ? Uniform::Blue : Uniform::Red, options.player, -800.0, 0.0, 0.0)),
      renderer_(field, RenderOptions{}, Rng::stream(options.seed, 100).next()),
      rng_(Rng::stream(options.seed, 200)),
      labels_(hal::kMaxCameraWidth * hal::kMaxCameraHeight),
      lastImage_(hal::kMaxCameraBytes),
      network_(nullptr, 0),
      audioRng_(Rng::stream(options.seed, 300)) {
  ownWorld_->placeBall(0.0, 0.0);
  if (!options.lockstep) udp_ = std::make_unique<hal::UdpNetwork>(options.bindAddress, options.sendAddress);
}

SimBackend::SimBackend(const hal::BackendOptions& options, World& world, int robot, PacketRouter* router)
    : PacedBackend(options),
      world_(&world),
      robot_(robot),
      renderer_(world.field(), RenderOptions{},
                Rng::stream(options.seed, 100 + static_cast<std::uint64_t>(robot)).next()),
      rng_(Rng::stream(options.seed, 200 + static_cast<std::uint64_t>(robot))),
      labels_(hal::kMaxCameraWidth * hal::kMaxCameraHeight),
      lastImage_(hal::kMaxCameraBytes),
      network_(router, robot),
      audioRng_(Rng::stream(options.seed, 300 + static_cast<std::uint64_t>(robot))) {}

void SimBackend::setFailures(const Failures& failures) {
  std::lock_guard lock(mutex());
  failures_ = failures;
  auto& r = world_->robot(robot_);
  r.jointStuck = {};
  if (failures.stuckJoint >= 0 && static_cast<std::size_t>(failures.stuckJoint) < hal::kJointCount)
    r.jointStuck[static_cast<std::size_t>(failures.stuckJoint)] = true;
  r.fallen = failures.fallen;
}

void SimBackend::simulateStep(hal::TimeNs now, const hal::JointTargets& targets, hal::JointSensorFrame& sensors) {
  world_->setTargets(robot_, targets);
  if (ownWorld_) world_->step(static_cast<double>(options().motionPeriod) * 1e-9);
  const SimRobot& r = world_->robot(robot_);
  for (std::size_t j = 0; j < hal::kJointCount; ++j) sensors.angles[j] = r.angles[j] + rng_.normalf(0.0F, 0.002F);

  hal::ImuSample imu;
  // Gravity seen by the body: tipped by the body pitch, or sideways when fallen.
  const double g = 9.81;
  if (r.fallen) {
    imu.acceleration = {0.0F, static_cast<float>(g), 0.0F};
  } else {
    // At rest an accelerometer reads +g along the body's up: nose down (pitch > 0) tips it backwards.
    imu.acceleration = {static_cast<float>(-g * std::sin(r.bodyPitch)), 0.0F,
                        static_cast<float>(g * std::cos(r.bodyPitch))};
  }
  for (auto& a : imu.acceleration) a += rng_.normalf(0.0F, 0.05F);
  imu.timestamp = now;
  imu_.set(imu);

  const double nearest = world_->chestRangeMm(robot_);  // the ball or a robot straight ahead
  hal::PsdSample psd;
  psd.chestMm = static_cast<float>(std::max(50.0, nearest) + rng_.normal(0.0, 5.0));
  psd.chestValid = nearest < World::kChestPsdMaxMm;
  psd.headMm = psd.chestMm;
  psd.headValid = psd.chestValid;
  psd.timestamp = now;
  psd_.set(psd);
  hear(now);
}

void SimBackend::hear(hal::TimeNs now) {
  constexpr hal::TimeNs kBlockNs =
      static_cast<hal::TimeNs>(hal::kAudioBlockFrames) * 1'000'000'000 / hal::kAudioSampleRate;
  const SimRobot& r = world_->robot(robot_);
  while (static_cast<hal::TimeNs>(blocks_ + 1) * kBlockNs <= now) {
    // How hard the servos work: the legs' joint travel over the block, full at half a radian.
    double travel = 0.0;
    for (std::size_t j = 3; j < hal::kJointCount; ++j) travel += std::abs(r.angles[j] - anglesAtBlock_[j]);
    anglesAtBlock_ = r.angles;
    block_.timestamp = static_cast<hal::TimeNs>(blocks_) * kBlockNs;
    block_.sequence = ++blocks_;
    world_->sound().render(static_cast<double>(block_.timestamp) * 1e-9, r.x, r.y, r.removed ? 0.0 : travel / 0.5,
                           audioRng_, block_);
    microphones_.push(block_);
  }
}

// The image size is the robot model's camera (data/robots/*.yaml), which its loader keeps
// within the HAL's frame buffers.
void SimBackend::renderFrame(hal::TimeNs /*now*/, std::uint8_t* yuyv, std::uint16_t& width, std::uint16_t& height) {
  const hal::TimeNs start = costNow();
  const CameraView camera = world_->camera(robot_);
  width = static_cast<std::uint16_t>(camera.width);
  height = static_cast<std::uint16_t>(camera.height);
  const std::size_t bytes = std::size_t{width} * height * 2;
  switch (failures_.camera) {
    case Failures::Camera::Off:
      std::fill(yuyv, yuyv + bytes, std::uint8_t{0});
      visible_.count = 0;
      break;
    case Failures::Camera::Stuck:
      std::copy(lastImage_.begin(), lastImage_.begin() + static_cast<std::ptrdiff_t>(bytes), yuyv);
      break;
    case Failures::Camera::Ok:
    case Failures::Camera::Noisy:
      renderer_.render(sceneFor(*world_, robot_), camera, yuyv, labels_.data(), visible_);
      if (failures_.camera == Failures::Camera::Noisy)
        for (std::size_t i = 0; i < bytes; ++i) yuyv[i] = static_cast<std::uint8_t>(rng_.next() & 0xFF);
      std::copy(yuyv, yuyv + bytes, lastImage_.begin());
      break;
  }
  ++frames_;
  renderCost_ += costNow() - start;
}

}  // namespace trot::sim
