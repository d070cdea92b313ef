#pragma once
// The particle filter's weighting loops over particles stored as separate arrays (x, y, heading
// cosine and sine), written without branches so that the compiler runs four or more particles
// per instruction (this file's .cpp is built with -fopenmp-simd, -fno-math-errno and
// -fno-trapping-math; see worldmodel/CMakeLists.txt). Each function multiplies one observation's
// likelihood into every particle's weight; SelfLocalisation::update decides which observations
// count and how much.
#include <cmath>
#include <cstddef>

namespace trot::worldmodel::weighting {

struct ParticleLanes {
  const float* x = nullptr;
  const float* y = nullptr;
  const float* cosTheta = nullptr;
  const float* sinTheta = nullptr;
  std::size_t count = 0;
};

// Every likelihood is floor + keep x exp(-z^2 / 2): one wrong observation lowers a weight but
// never zeroes it.
struct Mixture {
  float floor = 0.05F;
  float keep = 0.95F;
};

// A landmark at a known field position, seen at a bearing (and, when distanceScale > 0, a
// distance). The bearing's variance grows with the landmark's angular half-width seen from the
// particle: variance + (widthSigma / max(distance, minDistance))^2 (widthSigma 0: no width term).
struct LandmarkTerm {
  float targetX = 0.0F;
  float targetY = 0.0F;
  float cosBearing = 1.0F;
  float sinBearing = 0.0F;
  float bearingVariance = 1.0F;
  float widthSigma = 0.0F;
  float minDistance = 1.0F;
  float distance = 0.0F;
  float distanceScale = 0.0F;  // 1 / (2 sigma^2); 0: bearing only
  float distanceSlack = 0.0F;  // a measured distance up to this much beyond the expected one fits
};

// Measured minus expected distance, where anything from the expected distance to `slack` beyond it
// fits exactly: a goal's foot in the image is where its coloured inside meets the ground, anywhere
// from the goal line (the posts) to the back wall (the goal's depth) behind it. Selects only.
inline float rangeResidual(float measured, float expected, float slack) {
  const float over = measured - expected;
  const float inside = over > 0.0F ? (over < slack ? over : slack) : 0.0F;
  return over - inside;
}
void weighLandmark(const ParticleLanes& particles, const LandmarkTerm& term, Mixture mixture, double* weights);

// The distance map of the field lines: cells of `cell` mm from (minX, minY), width x height,
// row-major. Points beyond it are as far from a line as the nearest cell plus their distance
// from the map's edge.
struct LineMapView {
  const float* cells = nullptr;
  int width = 0;
  int height = 0;
  float minX = 0.0F;
  float minY = 0.0F;
  float cell = 1.0F;
};
// Distance (mm) from the field point (x, y) to the nearest line: the nearest cell's value plus the
// point's distance from the map's edge when it lies beyond it. Selects only, so it inlines into the
// vectorised line-point loop; SelfLocalisation::lineDistance is this too.
inline float lineMapDistance(const LineMapView& map, float x, float y) {
  const float fx = (x - map.minX) * (1.0F / map.cell);
  const float fy = (y - map.minY) * (1.0F / map.cell);
  const auto lastColumn = static_cast<float>(map.width - 1);
  const auto lastRow = static_cast<float>(map.height - 1);
  const float cx = fx > 0.0F ? (fx < lastColumn ? fx : lastColumn) : 0.0F;
  const float cy = fy > 0.0F ? (fy < lastRow ? fy : lastRow) : 0.0F;
  // cx and cy are >= 0, so truncating x + 0.5 rounds to the nearest cell (lround would not vectorise).
  const int column = static_cast<int>(cx + 0.5F);  // NOLINT(bugprone-incorrect-roundings)
  const int row = static_cast<int>(cy + 0.5F);     // NOLINT(bugprone-incorrect-roundings)
  const float ox = fx - cx;
  const float oy = fy - cy;
  return map.cells[row * map.width + column] + std::sqrt(ox * ox + oy * oy) * map.cell;
}

// A line point seen at (pointX, pointY) in the robot frame; scale = 1 / (2 sigma^2).
void weighLinePoint(const ParticleLanes& particles, float pointX, float pointY, float scale, Mixture mixture,
                    LineMapView map, float* lineWeights);

// weights[i] *= lineWeights[i]^exponent (exponent <= 1: a frame's line points share its
// projection error, so together they count as fewer independent observations).
void applyLineWeights(const float* lineWeights, float exponent, std::size_t count, double* weights);

// The sum over particles of weight^exponent: with exponent 1 / (number of observations), the mean
// per-observation fit of the set (0 for weights that are not positive).
double sumOfPowers(const double* weights, float exponent, std::size_t count);

}  // namespace trot::worldmodel::weighting
