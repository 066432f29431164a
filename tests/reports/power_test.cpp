// The power and binomial reports' text; the numbers are tested in tests/analysis and the
// command's flags in tests/app.

#include "depthcue/reports/power.hpp"

#include <catch2/catch.hpp>

using namespace depthcue;

TEST_CASE("a power report says the effect, the design and the answer") {
  // R: pwr.anova.test(f = 0.28, k = 4, n = 20) gives power = 0.5149793.
  CHECK(reports::powerText(reports::powerAtN(0.28, 0.05, 4, 20)) ==
        "effect: Cohen's f = 0.28\n"
        "design: one-way ANOVA, 4 groups of 20, alpha = 0.05\n"
        "power: 0.5149793\n");
  const reports::AnovaEffect effect = reports::effectFromAnova(2.485, 1, 17);
  reports::PowerReport fromAnova = reports::nForPower(effect.cohenF, 0.05, 2, 0.8);
  fromAnova.from = effect;
  CHECK(reports::powerText(fromAnova) ==
        "effect: Cohen's f = 0.38233 (from F(1, 17) = 2.485: partial eta^2 = 0.127534)\n"
        "design: one-way ANOVA, 2 groups, alpha = 0.05\n"
        "n per group for 80% power: 28 (56 in total; power 0.8023135)\n");
}
