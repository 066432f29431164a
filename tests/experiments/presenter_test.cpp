#include "depthcue/experiments/presenter.hpp"

#include <catch2/catch.hpp>
#include <vector>

using namespace depthcue::experiments;

TEST_CASE("a frame whose interval exceeds 1.5 refresh periods counts the refreshes it missed") {
  const double p = 1.0 / 60.0;
  CHECK(countDroppedFrames(std::vector<double>{}, 60.0) == 0);
  CHECK(countDroppedFrames(std::vector<double>{5.0}, 60.0) == 0);
  CHECK(countDroppedFrames(std::vector<double>{0, p, 2 * p, 3 * p}, 60.0) == 0);
  // 1.49 periods is jitter, not a drop; 1.51 periods is one missed refresh.
  CHECK(countDroppedFrames(std::vector<double>{0, 1.49 * p}, 60.0) == 0);
  CHECK(countDroppedFrames(std::vector<double>{0, 1.51 * p}, 60.0) == 1);
  // 2.6 periods: the old frame stood for about three refreshes, so two were missed.
  CHECK(countDroppedFrames(std::vector<double>{0, p, 3.6 * p}, 60.0) == 2);
  CHECK(countDroppedFrames(std::vector<double>{0, 2 * p, 4 * p, 5 * p}, 60.0) == 2);
}

namespace {

// A presenter on a scripted clock: flip f comes at the times listed.
class ScriptedPresenter final : public Presenter {
public:
  explicit ScriptedPresenter(std::vector<double> flips) : flips_(std::move(flips)) {}
  void setTrial(const PreparedTrial& trial) override { blank_ = trial.scene.polylines.empty(); }
  Flip present(double exposureTimeS) override {
    asked_.push_back(exposureTimeS);
    return Flip{flips_.at(next_++)};
  }
  bool measuresFlips() const override { return true; }
  std::vector<double> asked_;

private:
  std::vector<double> flips_;
  std::size_t next_ = 0;
  bool blank_ = true;
};

} // namespace

TEST_CASE("an exposure asks for frames at whole periods and measures its flips") {
  const double p = 1.0 / 60.0;
  // Three frames, the second late by a period, then the black frame.
  ScriptedPresenter presenter({10.0, 10.0 + 2 * p, 10.0 + 3 * p, 10.0 + 4 * p});
  const Presentation shown = presentExposure(presenter, PreparedTrial{}, 3, 60.0,
                                             depthcue::protocols::AfterExposure::Black);
  REQUIRE(presenter.asked_.size() == 4);
  CHECK(presenter.asked_[1] == Approx(p));
  CHECK(presenter.asked_[3] == Approx(3 * p)); // the black frame, after the exposure
  CHECK(shown.framesShown == 3);
  CHECK(shown.exposureMs == Approx(50.0));
  CHECK(shown.onsetS == 10.0);
  CHECK(shown.flipTimesS.size() == 3);
  CHECK(shown.framesDropped == 1);
}
