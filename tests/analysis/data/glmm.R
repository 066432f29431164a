# The reference values of tests/analysis/glmm_test.cpp:
#   Rscript glmm.R > glmm_r.txt
# (R 4.2.2 with Debian 12's r-cran-lme4 1.1-31, installed as a dev tool only)
# Simulated trial data (seeded), aggregated to one "cell" line per subject and condition:
# subject index (0-based), the fixed-effects row of model.matrix (treatment coding), the
# correct count and the trials. Each "fit" line: label, lme4's log-likelihood, then the
# fixed effects, their SEs and theta, each list after its name, then:
#   tight_loglik: lme4's own deviance function at its optimum with the penalized IRLS run to
#     tolPwrss = 1e-13 (glmer's default 1e-7 leaves the reported log-likelihood about 1e-5
#     off, which moves its optimum by up to 1e-4 relative);
#   se_exact: the SEs from numDeriv's Richardson-extrapolated Hessian of that tight deviance
#     (glmer's own finite-difference Hessian of the noisy deviance is 0.2 % off).
suppressMessages(library(lme4))
options(digits = 17)
g <- function(x) sprintf("%.17g", x)
emit <- function(label, data, formula, family, nAGQ) {
  m <- glmer(formula, data = data, family = family, nAGQ = nAGQ,
             control = glmerControl(optimizer = "bobyqa", optCtrl = list(maxfun = 1e5)))
  tight <- glmer(formula, data = data, family = family, nAGQ = nAGQ, devFunOnly = TRUE,
                 control = glmerControl(tolPwrss = 1e-13))
  x <- c(getME(m, "theta"), fixef(m))
  H <- numDeriv::hessian(tight, x)
  seExact <- sqrt(diag(solve(H / 2)))[-seq_along(getME(m, "theta"))]
  cat("fit", label, "loglik", g(as.numeric(logLik(m))),
      "beta", g(fixef(m)), "se", g(sqrt(diag(as.matrix(vcov(m))))), "theta", g(getME(m, "theta")),
      "singular", isSingular(m), "tight_loglik", g(-tight(x) / 2), "se_exact", g(seExact), "\n")
  m
}
cells <- function(label, data) {
  X <- model.matrix(~ cond, data = data)
  key <- interaction(data$subject, data$cond, drop = TRUE)
  for (k in levels(key)) {
    rows <- which(key == k)
    cat("cell", label, as.integer(data$subject[rows[1]]) - 1, g(X[rows[1], ]),
        sum(data$correct[rows]), length(rows), "\n")
  }
}
simulate <- function(seed, subjects, trials, effects, sdIntercept, sdSlope = 0, link = "logit") {
  set.seed(seed)
  k <- length(effects)
  d <- expand.grid(trial = seq_len(trials), cond = factor(paste0("c", seq_len(k))),
                   subject = factor(sprintf("s%02d", seq_len(subjects))))
  b0 <- rnorm(subjects, sd = sdIntercept)
  b1 <- rnorm(subjects, sd = sdSlope)
  eta <- effects[as.integer(d$cond)] + b0[as.integer(d$subject)] +
         (as.integer(d$cond) > 1) * b1[as.integer(d$subject)]
  p <- if (link == "logit") plogis(eta) else pnorm(eta)
  d$correct <- rbinom(nrow(d), 1, p)
  d
}
# Three conditions, random intercepts: Laplace and 10-point AGQ, both links.
d1 <- simulate(20261222, 24, 40, c(0.4, 1.1, 1.6), 0.8)
cells("three", d1)
emit("three_logit_laplace", d1, correct ~ cond + (1 | subject), binomial("logit"), 1)
emit("three_logit_agq10", d1, correct ~ cond + (1 | subject), binomial("logit"), 10)
emit("three_probit_laplace", d1, correct ~ cond + (1 | subject), binomial("probit"), 1)
emit("three_probit_agq7", d1, correct ~ cond + (1 | subject), binomial("probit"), 7)
m0 <- glmer(correct ~ 1 + (1 | subject), data = d1, family = binomial, nAGQ = 10)
cat("fit three_logit_agq10_null loglik", g(as.numeric(logLik(m0))), "\n")
# Two conditions with a random slope: (1 + cond | subject), Laplace.
d2 <- simulate(7, 30, 40, c(0.2, 1.0), 0.7, 1.2)
cells("slope", d2)
emit("slope_logit_laplace", d2, correct ~ cond + (1 + cond | subject), binomial("logit"), 1)
# Few trials per subject and a subject variance near 0.
d3 <- simulate(11, 12, 8, c(0.0, 0.8), 0.05)
cells("small", d3)
emit("small_logit_agq5", d3, correct ~ cond + (1 | subject), binomial("logit"), 5)
# Stress: cells from 3 to 200000 trials (unbalanced by five orders of magnitude) and rates
# near 0 and 1. Fitted to the counts, cbind(k, n - k): glmer's deviance function is then
# relative to the saturated model, whose Bernoulli log-likelihood (sum of k log(k/n) +
# (n - k) log(1 - k/n)) is added back to give the 0/1 trials' log L that depthcue reports.
set.seed(13)
big <- data.frame(subject = factor(rep(sprintf("s%d", 1:8), each = 2)),
                  cond = factor(rep(c("c1", "c2"), 8)),
                  n = c(3, 200000, 50, 120000, 7, 90000, 1000, 5, 20000, 11, 400, 60000, 9, 30, 150000, 4))
u <- rnorm(8, sd = 0.5)
big$k <- rbinom(16, big$n, plogis(c(-2.5, 3.1)[as.integer(big$cond)] + u[as.integer(big$subject)]))
for (i in seq_len(nrow(big))) {
  cat("cell big", as.integer(big$subject[i]) - 1, 1, as.integer(big$cond[i] == "c2"), big$k[i], big$n[i], "\n")
}
# (glmer's penalized IRLS cannot reach tolPwrss = 1e-13 on these counts; 1e-10 it can.)
mb <- glmer(cbind(k, n - k) ~ cond + (1 | subject), data = big, family = binomial, nAGQ = 10,
            control = glmerControl(optimizer = "bobyqa", tolPwrss = 1e-10))
tb <- glmer(cbind(k, n - k) ~ cond + (1 | subject), data = big, family = binomial, nAGQ = 10,
            devFunOnly = TRUE, control = glmerControl(tolPwrss = 1e-10))
xb <- c(getME(mb, "theta"), fixef(mb))
xlogx <- function(a, b) ifelse(a == 0, 0, a * log(a / b))
saturated <- sum(xlogx(big$k, big$n) + xlogx(big$n - big$k, big$n))
Hb <- numDeriv::hessian(tb, xb)
cat("fit big_logit_agq10 loglik", g(-tb(xb) / 2 + saturated), "beta", g(fixef(mb)),
    "se", g(sqrt(diag(as.matrix(vcov(mb))))), "theta", g(getME(mb, "theta")), "singular",
    isSingular(mb), "tight_loglik", g(-tb(xb) / 2 + saturated), "se_exact",
    g(sqrt(diag(solve(Hb / 2)))[-1]), "\n")
