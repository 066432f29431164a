# The reference values of tests/analysis/comparisons_test.cpp, on R's chickwts (weight by feed,
# six unequal groups of 10 to 14 chicks) and warpbreaks (breaks by tension, 3 x 18):
#   Rscript comparisons.R > comparisons_r.txt   (R 4.2.2, Debian's r-base-core)
# Lines: "label first second diff lwr upr p" per pair, in TukeyHSD's order (second - first).
# R's qtukey stops at 4 digits (eps = 0.0001), so its Tukey intervals are only that accurate;
# its ptukey keeps about 11 digits at these p.
options(digits = 17, warn = -1)
row <- function(label, a, b, d, lwr, upr, p)
  cat(sprintf("%s %s %s %.17g %.17g %.17g %.17g\n", label, a, b, d, lwr, upr, p))
tukey <- function(label, formula, data) {
  t <- TukeyHSD(aov(formula, data = data))[[1]]
  for (i in seq_len(nrow(t))) {
    pair <- strsplit(rownames(t)[i], "-")[[1]]
    row(label, pair[2], pair[1], t[i, "diff"], t[i, "lwr"], t[i, "upr"], t[i, "p adj"])
  }
}
tukey("tukey_chickwts", weight ~ feed, chickwts)
tukey("tukey_warpbreaks", breaks ~ tension, warpbreaks)
# Games-Howell (as rstatix::games_howell_test) from its definition, every pair.
gh <- function(label, y, g) {
  lv <- levels(g); k <- length(lv)
  for (i in 1:(k - 1)) for (j in (i + 1):k) {
    a <- y[g == lv[i]]; b <- y[g == lv[j]]
    va <- var(a) / length(a); vb <- var(b) / length(b)
    se <- sqrt(va + vb); df <- (va + vb)^2 / (va^2 / (length(a) - 1) + vb^2 / (length(b) - 1))
    d <- mean(b) - mean(a); half <- qtukey(0.95, k, df) / sqrt(2) * se
    row(label, lv[i], lv[j], d, d - half, d + half,
        ptukey(abs(d) / se * sqrt(2), k, df, lower.tail = FALSE))
  }
}
gh("gameshowell_chickwts", chickwts$weight, chickwts$feed)
# pairwise.t.test: adjusted p of every pair (the "diff lwr upr" columns are 0: R gives none).
pw <- function(label, y, g, pool, adjust) {
  t <- pairwise.t.test(y, g, pool.sd = pool, p.adjust.method = adjust)$p.value
  for (j in colnames(t)) for (i in rownames(t)) if (!is.na(t[i, j]))
    row(label, j, i, 0, 0, 0, t[i, j])
}
pw("pooled_holm_chickwts", chickwts$weight, chickwts$feed, TRUE, "holm")
pw("pooled_bonferroni_chickwts", chickwts$weight, chickwts$feed, TRUE, "bonferroni")
pw("pooled_bh_chickwts", chickwts$weight, chickwts$feed, TRUE, "BH")
pw("pooled_none_chickwts", chickwts$weight, chickwts$feed, TRUE, "none")
pw("welch_holm_chickwts", chickwts$weight, chickwts$feed, FALSE, "holm")
pw("welch_bh_chickwts", chickwts$weight, chickwts$feed, FALSE, "BH")
# p.adjust on a vector with ties and p = 1.
p <- c(0.01, 0.04, 0.04, 0.2, 0.5, 1, 0.001, 0.03)
for (m in c("holm", "bonferroni", "BH"))
  cat(sprintf("padjust_%s %s\n", m, paste(sprintf("%.17g", p.adjust(p, m)), collapse = " ")))
# Estimated marginal means of a one-way model (as emmeans): mean, pooled SE, t interval.
fit <- aov(weight ~ feed, data = chickwts); ms <- sum(residuals(fit)^2) / fit$df.residual
for (f in levels(chickwts$feed)) {
  y <- chickwts$weight[chickwts$feed == f]; se <- sqrt(ms / length(y))
  half <- qt(0.975, fit$df.residual) * se
  cat(sprintf("emmean_chickwts %s %d %.17g %.17g %.17g %.17g\n", f, length(y), mean(y), se,
              mean(y) - half, mean(y) + half))
}
cat(sprintf("data_chickwts %s\n", paste(sprintf("%s:%g", chickwts$feed, chickwts$weight), collapse = " ")))
cat(sprintf("data_warpbreaks %s\n", paste(sprintf("%s:%g", warpbreaks$tension, warpbreaks$breaks), collapse = " ")))
# The eta^2 interval by inverting the noncentral F (Steiger 2004) with R's own pf and uniroot:
# "label f df1 df2 ncp_low ncp_high eta2_low eta2_high".
ncp <- function(target, f, df1, df2) {
  g <- function(l) pf(f, df1, df2, ncp = l) - target
  if (g(0) <= 0) return(0)
  hi <- max(1, f * df1); while (g(hi) > 0) hi <- hi * 2
  uniroot(g, c(0, hi), tol = 1e-13)$root
}
eta2ci <- function(label, f, df1, df2) {
  lo <- ncp(0.975, f, df1, df2); hi <- ncp(0.025, f, df1, df2); n <- df1 + df2 + 1
  cat(sprintf("%s %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", label, f, df1, df2, lo, hi,
              lo / (lo + n), hi / (hi + n)))
}
s <- summary(aov(weight ~ feed, data = chickwts))[[1]]
eta2ci("eta2ci_chickwts", s[1, "F value"], s[1, "Df"], s[2, "Df"])
s <- summary(aov(breaks ~ tension, data = warpbreaks))[[1]]
eta2ci("eta2ci_warpbreaks", s[1, "F value"], s[1, "Df"], s[2, "Df"])
eta2ci("eta2ci_weak", 1.2, 2, 27)   # the lower bound is 0
eta2ci("eta2ci_null", 0.05, 3, 40)  # both bounds 0
