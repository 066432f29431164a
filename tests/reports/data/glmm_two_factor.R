# The reference values of tests/reports/glmm_test.cpp:
#   Rscript glmm_two_factor.R > glmm_two_factor_r.txt   (it also writes glmm_two_factor.csv;
#   R 4.2.2 with Debian 12's r-cran-lme4 1.1-31, a dev tool only)
# Simulated 0/1 trials of 20 subjects in a 2 x 3 within design, written aggregated (one row
# per subject and cell: correct of total); glmer is fitted to the expanded 0/1 trials, so its
# log-likelihood is the Bernoulli one depthcue reports. The likelihood-ratio tests compare
# each term after the terms that do not contain it.
suppressMessages(library(lme4))
set.seed(5)
subjects <- 20; trials <- 25
d <- expand.grid(trial = seq_len(trials), b = factor(c("b1", "b2", "b3")), a = factor(c("lf", "mon")),
                 subject = factor(sprintf("p%02d", seq_len(subjects))))
u <- rnorm(subjects, sd = 0.9)
eta <- 0.3 + 0.8 * (d$a == "lf") + c(0, 0.4, 0.9)[as.integer(d$b)] +
       0.5 * (d$a == "lf" & d$b == "b3") + u[as.integer(d$subject)]
d$correct <- rbinom(nrow(d), 1, plogis(eta))
agg <- aggregate(correct ~ subject + a + b, data = d, FUN = sum)
agg$total <- trials
agg <- agg[order(agg$subject, agg$a, agg$b), ]
write.csv(agg[, c("subject", "a", "b", "correct", "total")], "glmm_two_factor.csv",
          row.names = FALSE, quote = FALSE)
ctl <- glmerControl(optimizer = "bobyqa", tolPwrss = 1e-13)
fit <- function(f) glmer(f, data = d, family = binomial, nAGQ = 10, control = ctl)
full <- fit(correct ~ a * b + (1 | subject))
ab <- fit(correct ~ a + b + (1 | subject))
onlyA <- fit(correct ~ a + (1 | subject))
onlyB <- fit(correct ~ b + (1 | subject))
ll <- function(m) as.numeric(logLik(m))
cat(sprintf("loglik %.17g\n", ll(full)))
cat("beta", sprintf("%.17g", fixef(full)), "\n")
cat("se", sprintf("%.17g", sqrt(diag(as.matrix(vcov(full))))), "\n")
cat(sprintf("lr a %.17g\nlr b %.17g\nlr a:b %.17g\n", 2 * (ll(ab) - ll(onlyB)),
            2 * (ll(ab) - ll(onlyA)), 2 * (ll(full) - ll(ab))))
