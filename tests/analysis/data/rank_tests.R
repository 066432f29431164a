# The reference values of tests/analysis/rank_tests_test.cpp, from R's own tests:
#   Rscript rank_tests.R > rank_tests_r.txt   (R 4.2.2, Debian's r-base-core)
options(digits = 17, warn = -1)
show <- function(label, t) cat(sprintf("%s statistic %.17g p %.17g\n", label, t$statistic, t$p.value))
a <- c(0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0)   # sleep, drug 1
b <- c(1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4)      # sleep, drug 2
show("ranksum_sleep_ties_normal", wilcox.test(a, b))
show("signedrank_sleep_ties_normal", wilcox.test(a, b, paired = TRUE))
x <- c(1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30)    # ?wilcox.test: depression
y <- c(0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29)
show("signedrank_depression_exact", wilcox.test(x, y, paired = TRUE))
show("ranksum_depression_ties_normal", wilcox.test(x, y))
u <- c(0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46)  # ?wilcox.test: permeability
v <- c(1.15, 0.88, 0.90, 0.74, 1.21)
show("ranksum_permeability_exact", wilcox.test(u, v))
show("kruskal_airquality", kruskal.test(Ozone ~ Month, data = airquality))
rt <- matrix(c(5.40, 5.50, 5.55, 5.85, 5.70, 5.75, 5.20, 5.60, 5.50, 5.55, 5.50, 5.40,
               5.90, 5.85, 5.70, 5.45, 5.55, 5.60, 5.40, 5.40, 5.35, 5.45, 5.50, 5.35,
               5.25, 5.15, 5.00, 5.85, 5.80, 5.70, 5.25, 5.20, 5.10, 5.65, 5.55, 5.45,
               5.60, 5.35, 5.45, 5.05, 5.00, 4.95, 5.50, 5.50, 5.40, 5.45, 5.55, 5.50,
               5.55, 5.55, 5.35, 5.45, 5.50, 5.55, 5.50, 5.45, 5.25, 5.65, 5.60, 5.40,
               5.70, 5.65, 5.55, 6.30, 6.30, 6.25),
             nrow = 22, byrow = TRUE)                              # ?friedman.test: RoundingTimes
show("friedman_rounding_times", friedman.test(rt))
cat(sprintf("airquality_ozone_by_month %s\n", paste(sprintf("%d:%g", airquality$Month[!is.na(airquality$Ozone)], airquality$Ozone[!is.na(airquality$Ozone)]), collapse = " ")))
