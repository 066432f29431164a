#include "depthcue/core/error.hpp"
#include "depthcue/renderer/macro_cells.hpp"
#include "depthcue/renderer/preintegration.hpp"
#include "depthcue/renderer/transfer_function.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace depthcue;
using namespace depthcue::renderer;

namespace {

// A function with steep ramps and a spike, the case pre-integration exists for.
TransferFunction spikyFunction() {
  TransferFunction f;
  f.points = {{0.0, {0.0, 0.0, 0.0, 0.0}},  {0.3, {0.1, 0.2, 0.9, 0.0}},
              {0.32, {1.0, 0.5, 0.0, 0.9}}, {0.34, {0.2, 0.9, 0.1, 0.05}},
              {0.7, {0.9, 0.9, 0.9, 0.3}},  {1.0, {1.0, 0.2, 0.2, 1.0}}};
  return f;
}

// The table as the pre-integration model reads it: τ and colour linear between entries.
struct LinearModel {
  const TransferFunctionTable& table;
  double tau(double s) const { return interp(s, 3, true); }
  double colour(double s, int c) const { return interp(s, c, false); }
  double interp(double s, int channel, bool asTau) const {
    const double x = s * static_cast<double>(table.size() - 1);
    const auto i = std::min(static_cast<std::size_t>(x), table.size() - 2);
    const double w = x - static_cast<double>(i);
    auto value = [&](std::size_t k) {
      const double v = table.rgba[k][channel];
      return asTau ? -std::log(1.0 - std::min(v, kMaxEntryAlpha)) : v;
    };
    return (1.0 - w) * value(i) + w * value(i + 1);
  }
};

} // namespace

TEST_CASE("a transfer function table interpolates linearly between its points") {
  TransferFunction f;
  f.points = {{0.25, {0.0, 0.2, 0.4, 0.0}}, {0.75, {1.0, 0.2, 0.0, 1.0}}};
  const auto table = sampleTransferFunction(f, 5); // values 0, .25, .5, .75, 1
  REQUIRE(table.size() == 5);
  CHECK(table.rgba[0].a == Approx(0.0)); // constant before the first point
  CHECK(table.rgba[2].r == Approx(0.5));
  CHECK(table.rgba[2].b == Approx(0.2));
  CHECK(table.rgba[2].a == Approx(0.5));
  CHECK(table.rgba[4].r == Approx(1.0)); // constant after the last point
  CHECK(transferFunctionEntries(8) == 256);
  CHECK(transferFunctionEntries(16) > 256);
}

TEST_CASE("invalid transfer functions are rejected with the offending point named") {
  TransferFunction empty;
  CHECK_THROWS_WITH(sampleTransferFunction(empty, 256), "transfer function: no points");
  TransferFunction unsorted;
  unsorted.points = {{0.5, {1, 1, 1, 1}}, {0.5, {1, 1, 1, 1}}};
  CHECK_THROWS_WITH(validateTransferFunction(unsorted),
                    "transfer function: point 2: value 0.5 does not increase on the previous "
                    "point's 0.5");
  TransferFunction outside;
  outside.points = {{0.0, {1, 1, 1.5, 1}}};
  CHECK_THROWS_WITH(validateTransferFunction(outside),
                    "transfer function: point 1: channel b = 1.5 is outside [0, 1]");
}

TEST_CASE("opacity correction composes: two half steps make one full step") {
  const double alpha = 0.3;
  const double half = opacityCorrected(alpha, 0.5);
  CHECK(1.0 - (1.0 - half) * (1.0 - half) == Approx(alpha).epsilon(1e-12));
  CHECK(opacityCorrected(alpha, 1.0) == Approx(alpha));
  CHECK(opacityCorrected(alpha, 3.0) == Approx(1.0 - 0.7 * 0.7 * 0.7));
}

TEST_CASE("pre-integrated opacity matches brute-force integration of the extinction") {
  const auto table = sampleTransferFunction(spikyFunction(), 256);
  const LinearModel model{table};
  for (const double length : {0.5, 1.0, 2.5}) {
    const auto pre = buildPreintegrationTable(table, length);
    for (const auto& [f, b] : {std::pair{10, 240}, {76, 90}, {90, 76}, {81, 82}, {200, 130}}) {
      const double sf = f / 255.0;
      const double sb = b / 255.0;
      // Midpoint rule along the segment: optical depth ∫ τ(s(t)) dt over d reference lengths.
      constexpr int kSteps = 20000;
      double depth = 0.0;
      glm::dvec3 weighted(0.0);
      double tauSum = 0.0;
      for (int k = 0; k < kSteps; ++k) {
        const double s = sf + (sb - sf) * (k + 0.5) / kSteps;
        const double dt = length / kSteps;
        const double tau = model.tau(s);
        depth += tau * dt;
        const glm::dvec3 c(model.colour(s, 0), model.colour(s, 1), model.colour(s, 2));
        weighted += tau * c;
        tauSum += tau;
      }
      const double alpha = 1.0 - std::exp(-depth);
      const glm::vec4 got = pre.at(static_cast<std::size_t>(f), static_cast<std::size_t>(b));
      INFO("length " << length << " front " << f << " back " << b);
      CHECK(got.a == Approx(alpha).margin(1e-5));
      // The table's colour is α × the extinction-weighted mean colour (see preintegration.hpp).
      const glm::dvec3 expected = alpha * weighted / tauSum;
      for (int c = 0; c < 3; ++c) {
        CHECK(got[c] == Approx(expected[c]).margin(1e-4));
        CHECK(got[c] <= got.a + 1e-6f);
      }
    }
  }
}

TEST_CASE("with constant colour the table is the exact emission-absorption integral") {
  TransferFunction f;
  f.points = {
      {0.0, {0.3, 0.6, 0.9, 0.0}}, {0.4, {0.3, 0.6, 0.9, 0.8}}, {1.0, {0.3, 0.6, 0.9, 0.1}}};
  const auto table = sampleTransferFunction(f, 256);
  const LinearModel model{table};
  const double length = 1.7;
  const auto pre = buildPreintegrationTable(table, length);
  for (const auto& [front, back] : {std::pair{0, 255}, {200, 30}, {100, 103}}) {
    const double sf = front / 255.0;
    const double sb = back / 255.0;
    // C = ∫ τ c exp(−∫ τ) dt along the segment, by the midpoint rule.
    constexpr int kSteps = 20000;
    double transmittance = 1.0;
    glm::dvec3 colour(0.0);
    for (int k = 0; k < kSteps; ++k) {
      const double s = sf + (sb - sf) * (k + 0.5) / kSteps;
      const double dt = length / kSteps;
      const double tau = model.tau(s);
      const glm::dvec3 c(model.colour(s, 0), model.colour(s, 1), model.colour(s, 2));
      colour += transmittance * (1.0 - std::exp(-tau * dt)) * c;
      transmittance *= std::exp(-tau * dt);
    }
    const glm::vec4 got = pre.at(static_cast<std::size_t>(front), static_cast<std::size_t>(back));
    INFO("front " << front << " back " << back);
    CHECK(got.a == Approx(1.0 - transmittance).margin(1e-5));
    for (int c = 0; c < 3; ++c) {
      CHECK(got[c] == Approx(colour[c]).margin(1e-5));
    }
  }
}

TEST_CASE("a pre-integrated segment of constant value is the opacity-corrected sample") {
  const auto table = sampleTransferFunction(spikyFunction(), 256);
  const auto pre = buildPreintegrationTable(table, 0.8);
  for (const std::size_t i : {0u, 82u, 128u, 255u}) {
    const glm::vec4 entry = table.rgba[i];
    const double alpha = opacityCorrected(std::min<double>(entry.a, kMaxEntryAlpha), 0.8);
    CHECK(pre.at(i, i).a == Approx(alpha).margin(1e-6));
    CHECK(pre.at(i, i).g == Approx(alpha * entry.g).margin(1e-6));
  }
}

TEST_CASE("pre-integration rejects an empty table and a non-positive length") {
  TransferFunctionTable tiny;
  tiny.rgba.resize(1);
  CHECK_THROWS_WITH(buildPreintegrationTable(tiny, 1.0),
                    "pre-integration: the transfer function table has 1 entries (at least 2 "
                    "needed)");
  const auto table = sampleTransferFunction(spikyFunction(), 16);
  CHECK_THROWS_WITH(buildPreintegrationTable(table, 0.0),
                    "pre-integration: segment length 0 must be > 0");
}

TEST_CASE("macro cells bound every trilinear sample and follow the transfer function") {
  stimuli::VolumeData volume;
  volume.dims = {20, 9, 9};
  std::vector<std::uint8_t> voxels(volume.voxelCount(), 0);
  // One bright voxel at x = 8: the first voxel of cell 1 along x, so cell 0 (whose samples
  // reach up to voxel 8) must see it too, and cell 2 must not.
  voxels[8 + 20 * (4 + 9 * 4)] = 200;
  volume.voxels = voxels;
  const MacroCellGrid grid = buildMacroCells(volume, 8);
  REQUIRE(grid.dims == glm::ivec3(3, 2, 2));
  auto cell = [&](int x, int y, int z) {
    return static_cast<std::size_t>(x + grid.dims.x * (y + grid.dims.y * z));
  };
  CHECK(grid.maxValue[cell(0, 0, 0)] == Approx(200.0 / 255.0));
  CHECK(grid.maxValue[cell(1, 0, 0)] == Approx(200.0 / 255.0));
  CHECK(grid.maxValue[cell(2, 0, 0)] == 0.0f);
  CHECK(grid.minValue[cell(1, 0, 0)] == 0.0f);

  TransferFunction f;
  f.points = {{0.0, {1, 1, 1, 0}}, {0.5, {1, 1, 1, 0}}, {0.6, {1, 1, 1, 1}}};
  const auto table = sampleTransferFunction(f, 256);
  const auto active = activeMacroCells(grid, CellCriterion::AnyOpacity, table, 0.5);
  CHECK(active[cell(0, 0, 0)] == 1);
  CHECK(active[cell(1, 0, 0)] == 1);
  CHECK(active[cell(2, 0, 0)] == 0);
  CHECK(active[cell(0, 1, 1)] == 0); // voxel (8, 4, 4) is on no border in y or z
  TransferFunction dark;
  dark.points = {{0.0, {1, 1, 1, 0}}, {0.9, {1, 1, 1, 0}}, {1.0, {1, 1, 1, 1}}};
  const auto none =
      activeMacroCells(grid, CellCriterion::AnyOpacity, sampleTransferFunction(dark, 256), 0.5);
  CHECK(std::count(none.begin(), none.end(), 1) == 0);
  const auto iso = activeMacroCells(grid, CellCriterion::AboveIso, table, 0.7);
  CHECK(iso[cell(0, 0, 0)] == 1);
  CHECK(iso[cell(2, 0, 0)] == 0);
}
