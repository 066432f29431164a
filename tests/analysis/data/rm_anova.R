# The reference values of tests/analysis/rm_anova_test.cpp:
#   Rscript rm_anova.R > rm_anova_r.txt   (R 4.2.2, Debian's r-base-core)
# One within-subject factor, Y[subject, level]: the univariate F of
# aov(y ~ cond + Error(subject / cond)); generalized eta^2 = SS_cond / (SS_cond + SS_subject +
# SS_error) from its sums of squares; sphericity from the multivariate fit lm(Y ~ 1):
# mauchly.test, and anova.mlm(test = "Spherical")'s epsilons and corrected p.
options(digits = 17)
report <- function(label, Y) {
  n <- nrow(Y); k <- ncol(Y)
  d <- data.frame(y = as.vector(t(Y)), cond = factor(rep(seq_len(k), n)),
                  subject = factor(rep(seq_len(n), each = k)))
  s <- summary(aov(y ~ cond + Error(subject / cond), data = d))
  w <- s[["Error: subject:cond"]][[1]]
  ssSubject <- s[["Error: subject"]][[1]][["Sum Sq"]][1]
  ges <- w[["Sum Sq"]][1] / (w[["Sum Sq"]][1] + ssSubject + w[["Sum Sq"]][2])
  fit <- lm(Y ~ 1)
  sph <- stats:::sphericity(SSD(fit), X = ~1, idata = data.frame(index = seq_len(k)))
  a <- anova(fit, X = ~1, test = "Spherical")
  m <- mauchly.test(fit, X = ~1)
  # mauchly.test's second-order term has "3 * p" with p = k where Anderson's series has
  # p = k - 1 (stats:::mauchly.test.SSD, R 4.2.2); its p recomputed with k - 1 throughout,
  # which depthcue follows. For k = 3 the term vanishes and both agree.
  pp <- k - 1; rdf <- n - 1
  rho <- 1 - (2 * pp^2 + pp + 2) / (6 * pp * rdf)
  w2 <- (pp + 2) * (pp - 1) * (pp - 2) * (2 * pp^3 + 6 * pp^2 + 3 * pp + 2) /
        (288 * (rdf * pp * rho)^2)
  z <- -rdf * rho * log(m$statistic)
  f <- pp * (pp + 1) / 2 - 1
  pr1 <- pchisq(z, f, lower.tail = FALSE); pr2 <- pchisq(z, f + 4, lower.tail = FALSE)
  anderson <- pr1 + w2 * (pr2 - pr1)
  cat(sprintf(paste("%s F %.17g df1 %.17g df2 %.17g p %.17g ges %.17g gg %.17g hf %.17g",
                    "gg_p %.17g hf_p %.17g mauchly_w %.17g mauchly_p %.17g mauchly_p_anderson %.17g\n"),
              label, w[["F value"]][1], w[["Df"]][1], w[["Df"]][2], w[["Pr(>F)"]][1], ges,
              sph$GG.eps, sph$HF.eps, a[["G-G Pr"]][1], a[["H-F Pr"]][1], m$statistic, m$p.value, anderson))
}
report("six_by_three", matrix(c(45, 50, 55, 42, 42, 45, 36, 41, 43, 39, 35, 40, 51, 55, 59,
                                44, 49, 56), ncol = 3, byrow = TRUE))
set.seed(20261221)
Y2 <- round(matrix(rnorm(40, mean = rep(c(10, 11, 13, 12), each = 10), sd = 2), ncol = 4) +
            rnorm(10, sd = 3), 2)
report("ten_by_four", Y2)
cat("ten_by_four_data", sprintf("%.2f", t(Y2)), "\n")
