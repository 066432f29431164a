# The reference values of tests/analysis/psychometric_comparison_test.cpp:
#   Rscript psychometric_comparison.R > psychometric_comparison_r.txt   (R 4.2.2)
# With guess and lapse 0 each psychometric model is a binomial GLM on the level axis a (x, or
# log x for the Weibull): Gauss = probit, logistic = logit, Weibull = cloglog on log x.
#   separate:        ~ 0 + g + g:a
#   equal slope:     ~ 0 + g + a
#   identical:       ~ a
#   equal threshold: eta = b_g (a - a_T) + q, q the link of the threshold proportion 0.75,
#                    profiled over a_T (optimize) with ~ 0 + g:I(a - a_T) and offset q.
# Log-likelihoods without binomial coefficients (as depthcue's). Each "group" line: label,
# group (0-based), then level correct total; each "result" line the five numbers.
options(digits = 17)
set.seed(20261222)
levels <- c(5, 10, 15, 20, 30, 40, 60)
ll <- function(m, d) { p <- fitted(m); sum(d$k * log(p) + (d$n - d$k) * log(1 - p)) }
run <- function(label, link, logAxis, mus, sigmas, trials = 40) {
  d <- do.call(rbind, lapply(seq_along(mus), function(g) {
    x <- levels
    p <- switch(link, probit = pnorm((x - mus[g]) / sigmas[g]),
                logit = plogis((x - mus[g]) / sigmas[g]),
                cloglog = 1 - exp(-(x / mus[g])^sigmas[g]))
    data.frame(g = factor(g - 1), x = x, k = rbinom(length(x), trials, p), n = trials)
  }))
  for (i in seq_len(nrow(d))) cat("group", label, as.character(d$g[i]), d$x[i], d$k[i], d$n[i], "\n")
  d$a <- if (logAxis) log(d$x) else d$x
  fam <- binomial(link)
  q <- switch(link, probit = qnorm(0.75), logit = qlogis(0.75), cloglog = log(-log(0.25)))
  sep <- glm(cbind(k, n - k) ~ 0 + g + g:a, family = fam, data = d,
             control = glm.control(epsilon = 1e-14, maxit = 100))
  slope <- glm(cbind(k, n - k) ~ 0 + g + a, family = fam, data = d,
               control = glm.control(epsilon = 1e-14, maxit = 100))
  ident <- glm(cbind(k, n - k) ~ a, family = fam, data = d,
               control = glm.control(epsilon = 1e-14, maxit = 100))
  thrLL <- function(aT) {
    d$c <- d$a - aT
    ll(glm(cbind(k, n - k) ~ 0 + g:c, offset = rep(q, nrow(d)), family = fam, data = d,
           control = glm.control(epsilon = 1e-14, maxit = 100)), d)
  }
  best <- optimize(thrLL, range(d$a) + c(-1, 1) * diff(range(d$a)), maximum = TRUE, tol = 1e-12)
  cat("result", label, "separate", sprintf("%.17g", ll(sep, d)), "threshold",
      sprintf("%.17g", best$objective), "slope", sprintf("%.17g", ll(slope, d)), "identical",
      sprintf("%.17g", ll(ident, d)), "common_threshold",
      sprintf("%.17g", if (logAxis) exp(best$maximum) else best$maximum), "\n")
}
run("gauss", "probit", FALSE, c(18, 24, 20), c(8, 12, 6))
run("logistic", "logit", FALSE, c(20, 28), c(5, 9))
run("weibull", "cloglog", TRUE, c(20, 30, 25), c(2.5, 1.8, 3))
