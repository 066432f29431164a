#include "depthcue/analysis/numerics.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace depthcue::analysis;

TEST_CASE("choleskySolve solves a symmetric positive definite system and refuses others") {
  // A = L L^T with L = [[2,0,0],[1,3,0],[-1,2,1]]; x = (1, -2, 3) gives b = A x.
  const Matrix a = {{4, 2, -2}, {2, 10, 5}, {-2, 5, 6}};
  std::vector<double> b = {4 * 1 + 2 * -2 + -2 * 3, 2 * 1 + 10 * -2 + 5 * 3,
                           -2 * 1 + 5 * -2 + 6 * 3};
  REQUIRE(choleskySolve(a, b));
  CHECK(b[0] == Approx(1.0));
  CHECK(b[1] == Approx(-2.0));
  CHECK(b[2] == Approx(3.0));

  std::vector<double> rhs = {1, 1};
  CHECK_FALSE(choleskySolve({{1, 2}, {2, 1}}, rhs)); // indefinite: eigenvalues 3 and -1
  CHECK_FALSE(choleskySolve({{0, 0}, {0, 1}}, rhs)); // singular
}

TEST_CASE("quantileType7 matches R's default quantile") {
  const std::vector<double> v = {4, 1, 3, 2}; // unsorted on purpose
  // quantile(c(1, 2, 3, 4), c(0, 0.25, 0.5, 0.9, 1)) in R: 1, 1.75, 2.5, 3.7, 4.
  CHECK(quantileType7(v, 0.0) == 1.0);
  CHECK(quantileType7(v, 0.25) == Approx(1.75));
  CHECK(quantileType7(v, 0.5) == Approx(2.5));
  CHECK(quantileType7(v, 0.9) == Approx(3.7));
  CHECK(quantileType7(v, 1.0) == 4.0);
  CHECK(quantileType7({7.0}, 0.3) == 7.0);
}

TEST_CASE("logistic inverts logit") {
  for (const double t : {1e-9, 0.01, 0.5, 0.75, 1.0 - 1e-9}) {
    CHECK(logistic(logit(t)) == Approx(t).epsilon(1e-12));
  }
  CHECK(logit(0.5) == 0.0);
}

namespace {

// f(x, y) = (x - cx)^2 + 4 (y - cy)^2 + x y, with its exact gradient and Hessian.
NewtonPoint quadratic(std::span<const double> p, double cx, double cy) {
  const double x = p[0];
  const double y = p[1];
  return {(x - cx) * (x - cx) + 4 * (y - cy) * (y - cy) + x * y,
          {2 * (x - cx) + y, 8 * (y - cy) + x},
          {{2, 1}, {1, 8}}};
}

} // namespace

TEST_CASE("boundedNewton finds an interior minimum, and one on a bound it holds there") {
  const auto f = [](std::span<const double> p) { return quadratic(p, 1.0, 0.5); };
  // Interior: 2(x - 1) + y = 0 and 8(y - 0.5) + x = 0 give x = 12/15, y = 6/15.
  const Box wide{{-10, -10}, {10, 10}, {true, true}};
  const BoundedNewtonResult inside = boundedNewton(f, {3.0, -2.0}, wide);
  CHECK(inside.x[0] == Approx(12.0 / 15.0));
  CHECK(inside.x[1] == Approx(6.0 / 15.0));
  CHECK(inside.positiveDefinite);
  CHECK(inside.active.size() == 2);

  // x capped at 0.25: the minimum lies on that bound, y = 0.5 - 0.25 / 8.
  const Box capped{{-10, -10}, {0.25, 10}, {true, true}};
  const BoundedNewtonResult edge = boundedNewton(f, {0.0, 0.0}, capped);
  CHECK(edge.x[0] == 0.25);
  CHECK(edge.x[1] == Approx(0.5 - 0.25 / 8.0));
  CHECK(edge.active == std::vector<std::size_t>{1});

  // A parameter that is not free stays where it started.
  const Box fixedX{{-10, -10}, {10, 10}, {false, true}};
  const BoundedNewtonResult held = boundedNewton(f, {2.0, 0.0}, fixedX);
  CHECK(held.x[0] == 2.0);
  CHECK(held.x[1] == Approx(0.5 - 2.0 / 8.0));
  CHECK(held.at.value == Approx(f(held.x).value));
}

TEST_CASE("boundedNewton damps an indefinite Hessian into a descent step") {
  // f = x^4 - x^2 + y^2 has a saddle at the origin's x and minima at x = +-1/sqrt(2).
  const auto f = [](std::span<const double> p) {
    const double x = p[0];
    const double y = p[1];
    return NewtonPoint{x * x * x * x - x * x + y * y,
                       {4 * x * x * x - 2 * x, 2 * y},
                       {{12 * x * x - 2, 0}, {0, 2}}};
  };
  const Box box{{-5, -5}, {5, 5}, {true, true}};
  const BoundedNewtonResult r = boundedNewton(f, {0.1, 1.0}, box);
  CHECK(r.x[0] == Approx(1.0 / std::sqrt(2.0)));
  CHECK(r.x[1] == Approx(0.0).margin(1e-12));
  CHECK(r.positiveDefinite);
}
