# The reference values of the estimated-marginal-means tests in
# tests/analysis/factorial_anova_test.cpp:
#   Rscript factorial_means.R > factorial_means_r.txt
# (R 4.2.2 with Debian 12's r-cran-afex 1.2-1 and r-cran-emmeans 1.8.4, dev tools only)
# emmeans on afex's aov_car fits (its multivariate model), the datasets of factorial_anova.R.
# "mean" lines: dataset factor level emmean SE df lower upper; "pair" lines: dataset factor
# adjust contrast estimate SE df t p (p adjusted as named).
suppressMessages(library(afex))
suppressMessages(library(emmeans))
g <- function(x) sprintf("%.17g", x)
emit <- function(label, model, factor, adjusts) {
  e <- emmeans(model, factor)
  s <- summary(e)
  for (i in seq_len(nrow(s))) {
    cat("mean", label, factor, as.character(s[[factor]][i]), g(s$emmean[i]), g(s$SE[i]), g(s$df[i]),
        g(s$lower.CL[i]), g(s$upper.CL[i]), "\n")
  }
  for (adjust in adjusts) {
    p <- summary(pairs(e, adjust = adjust))
    for (i in seq_len(nrow(p))) {
      cat("pair", label, factor, adjust, gsub(" ", "", as.character(p$contrast[i])), g(p$estimate[i]),
          g(p$SE[i]), g(p$df[i]), g(p$t.ratio[i]), g(p$p.value[i]), "\n")
    }
  }
}
data(obk.long, package = "afex")
obk <- suppressMessages(aov_car(value ~ treatment * gender + Error(id / (phase * hour)),
                                data = obk.long))
emit("obk", obk, "phase", c("tukey", "holm", "none"))
emit("obk", obk, "hour", c("tukey", "BH"))
emit("obk", obk, "treatment", c("tukey", "bonferroni"))
emit("obk", obk, "gender", c("tukey"))
data(Moore, package = "carData")
Moore$id <- factor(seq_len(nrow(Moore)))
moore <- suppressMessages(aov_car(conformity ~ fcategory * partner.status + Error(id), data = Moore))
emit("moore", moore, "fcategory", c("tukey", "holm"))
