# The reference values of tests/analysis/categorical_test.cpp, on tables from R's help pages
# and textbooks:
#   Rscript categorical.R > categorical_r.txt   (R 4.2.2, Debian's r-base-core)
# R's fisher.test finds its odds ratio and interval with uniroot's default tolerance
# (about 1e-4 of the value), so those columns hold only about 4 digits.
options(digits = 17, warn = -1)
chi <- function(label, t, correct = TRUE) {
  r <- chisq.test(t, correct = correct)
  cat(sprintf("%s statistic %.17g df %.17g p %.17g\n", label, r$statistic, r$parameter, r$p.value))
}
fis <- function(label, t) {
  r <- fisher.test(t)
  if (is.null(r$estimate)) {
    cat(sprintf("%s p %.17g\n", label, r$p.value))
  } else {
    cat(sprintf("%s p %.17g or %.17g low %.17g high %.17g\n", label, r$p.value, r$estimate,
                r$conf.int[1], r$conf.int[2]))
  }
}
# The same estimate and interval as fisher.test computes them (its dnhyper, mnhyper and
# pnhyper on R's dhyper) with uniroot at tol = 1e-15, for the digits fisher.test leaves out.
fis_tight <- function(label, t) {
  m <- sum(t[, 1]); n <- sum(t[, 2]); k <- sum(t[1, ]); x <- t[1, 1]
  lo <- max(0, k - n); hi <- min(k, m); support <- lo:hi
  logdc <- dhyper(support, m, n, k, log = TRUE)
  dn <- function(ncp) { d <- logdc + log(ncp) * support; d <- exp(d - max(d)); d / sum(d) }
  mn <- function(ncp) if (ncp == 0) lo else if (ncp == Inf) hi else sum(support * dn(ncp))
  pn <- function(q, ncp, upper) {
    if (ncp == 0) return(as.numeric(if (upper) q <= lo else q >= lo))
    sum(dn(ncp)[if (upper) support >= q else support <= q])
  }
  root <- function(f, below) {
    if (below) uniroot(f, c(0, 1), tol = 1e-15)$root
    else 1 / uniroot(function(t) f(1 / t), c(.Machine$double.eps, 1), tol = 1e-15)$root
  }
  mle <- if (x == lo) 0 else if (x == hi) Inf else {
    mu <- mn(1); if (mu == x) 1 else root(function(t) mn(t) - x, mu > x) }
  a <- 0.025
  up <- if (x == hi) Inf else { p <- pn(x, 1, FALSE); root(function(t) pn(x, t, FALSE) - a, p < a) }
  low <- if (x == lo) 0 else { p <- pn(x, 1, TRUE); root(function(t) pn(x, t, TRUE) - a, p > a) }
  cat(sprintf("%s or %.17g low %.17g high %.17g\n", label, mle, low, up))
}
# ?fisher.test: Agresti (1990) tea tasting, job satisfaction (4 x 4), convictions of twins.
tea <- matrix(c(3, 1, 1, 3), nrow = 2)
fis("fisher_tea", tea)
fis_tight("fisher_tight_tea", tea)
job <- matrix(c(1, 2, 1, 0, 3, 3, 6, 1, 10, 10, 14, 9, 6, 7, 12, 11), 4, 4)
fis("fisher_job", job)
convictions <- matrix(c(2, 10, 15, 3), nrow = 2)
fis("fisher_convictions", convictions)
fis_tight("fisher_tight_convictions", convictions)
fis("fisher_zero_cell", matrix(c(0, 5, 6, 2), nrow = 2))
fis_tight("fisher_tight_zero_cell", matrix(c(0, 5, 6, 2), nrow = 2))
fis("fisher_3x2", matrix(c(3, 5, 1, 7, 2, 6), nrow = 3))
# ?chisq.test: Agresti (2007) party identification by gender (2 x 3); a 2 x 2 with and
# without Yates; the convictions table.
M <- as.table(rbind(c(762, 327, 468), c(484, 239, 477)))
chi("chisq_party", M)
chi("chisq_convictions_yates", convictions)
chi("chisq_convictions_plain", convictions, FALSE)
chi("chisq_job", job)
# ?prop.test: smokers among lung-cancer patients (Fleiss 1981), first two groups.
pt <- function(label, x, n, correct = TRUE) {
  r <- prop.test(x, n, correct = correct)
  cat(sprintf("%s statistic %.17g p %.17g low %.17g high %.17g\n", label, r$statistic,
              r$p.value, r$conf.int[1], r$conf.int[2]))
}
pt("prop_smokers_yates", c(83, 90), c(86, 93))
pt("prop_smokers_plain", c(83, 90), c(86, 93), FALSE)
pt("prop_display", c(45, 30), c(60, 60))
pt("prop_small_delta", c(50, 51), c(100, 100))  # the correction is cut to |delta| / (1/n1 + 1/n2)
