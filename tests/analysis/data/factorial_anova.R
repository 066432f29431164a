# The reference values of tests/analysis/factorial_anova_test.cpp:
#   Rscript factorial_anova.R > factorial_anova_r.txt
# (R 4.2.2 with Debian 12's r-cran-afex 1.2-1 and r-cran-car 3.1-1, installed as dev tools only)
# Each dataset prints its design, one "unit" line per subject (0-based between levels, then
# the values of every within cell, the first within factor slowest), and one "effect" line
# per term and type from afex::aov_car (which calls car::Anova on the multivariate lm with
# contr.sum coding): df1 df2 SS errorSS F p ges pes, then GG eps, GG p, HF eps, HF p,
# Mauchly W, car's Mauchly p and the p of Anderson's series with d_T throughout (car writes
# the number of cells for d_T in one factor of the second-order term), NA where none.
suppressMessages(library(afex))
suppressMessages(library(car))
options(digits = 17)
g <- function(x) if (is.na(x)) "NA" else sprintf("%.17g", x)
anderson <- function(w, d, df) {
  if (is.na(w) || w <= 0) return(NA)
  rho <- 1 - (2 * d^2 + d + 2) / (6 * d * df)
  w2 <- (d + 2) * (d - 1) * (d - 2) * (2 * d^3 + 6 * d^2 + 3 * d + 2) / (288 * (df * d * rho)^2)
  z <- -df * rho * log(w)
  f <- d * (d + 1) / 2 - 1
  p1 <- pchisq(z, f, lower.tail = FALSE); p2 <- pchisq(z, f + 4, lower.tail = FALSE)
  p1 + w2 * (p2 - p1)
}
report <- function(label, data, dv, id, between, within) {
  cat("dataset", label, "between", paste0(between, ":", sapply(between, function(b) nlevels(data[[b]]))),
      "within", paste0(within, ":", sapply(within, function(w) nlevels(data[[w]]))), "\n")
  for (u in levels(data[[id]])) {
    rows <- data[data[[id]] == u, ]
    if (nrow(rows) == 0) next
    b <- sapply(between, function(f) as.integer(rows[[f]][1]) - 1)
    if (length(within) > 0) {
      ord <- do.call(order, lapply(within, function(w) as.integer(rows[[w]])))
      v <- rows[[dv]][ord]
    } else {
      v <- mean(rows[[dv]])
    }
    cat("unit", b, sprintf("%.17g", v), "\n")
  }
  err <- if (length(within) > 0) paste0("Error(", id, "/(", paste(within, collapse = "*"), "))")
         else paste0("Error(", id, ")")
  f <- as.formula(paste(dv, "~", paste(c(between, "1")[seq_len(max(1, length(between)))], collapse = "*"), "+", err))
  for (type in c(2, 3)) {
    a <- suppressMessages(aov_car(f, data = data, type = type, anova_table = list(es = c("ges", "pes"), correction = "none")))
    tab <- a$anova_table
    s <- if (length(within) > 0) suppressWarnings(summary(a$Anova, multivariate = FALSE)) else list()
    uni <- s$univariate.tests
    for (term in rownames(tab)) {
      ss <- NA; sse <- NA
      if (!is.null(uni)) { ss <- uni[term, "Sum Sq"]; sse <- uni[term, "Error SS"] }
      else { an <- a$Anova; ss <- an[term, "Sum Sq"]; sse <- an["Residuals", "Sum Sq"] }
      gg <- NA; ggp <- NA; hf <- NA; hfp <- NA; w <- NA; wp <- NA; wa <- NA
      if (!is.null(s$pval.adjustments) && term %in% rownames(s$pval.adjustments)) {
        pa <- s$pval.adjustments
        gg <- pa[term, "GG eps"]; ggp <- pa[term, "Pr(>F[GG])"]
        hf <- pa[term, "HF eps"]; hfp <- pa[term, "Pr(>F[HF])"]
        w <- s$sphericity.tests[term, "Test statistic"]; wp <- s$sphericity.tests[term, "p-value"]
        wf <- intersect(strsplit(term, ":")[[1]], within)
        dT <- prod(sapply(wf, function(x) nlevels(data[[x]]) - 1))
        wa <- anderson(w, dT, tab[term, "den Df"] / dT)
      }
      cat("effect", label, type, term, g(tab[term, "num Df"]), g(tab[term, "den Df"]), g(ss), g(sse),
          g(tab[term, "F"]), g(tab[term, "Pr(>F)"]), g(tab[term, "ges"]), g(tab[term, "pes"]),
          g(gg), g(ggp), g(hf), g(hfp), g(w), g(wp), g(wa), "\n")
    }
  }
}

# afex's obk.long (O'Brien & Kaiser 1985): treatment (3) x gender (2) between, unbalanced
# (16 subjects); phase (3) x hour (5) within.
data(obk.long, package = "afex")
report("obk", obk.long, "value", "id", c("treatment", "gender"), c("phase", "hour"))

# carData's Moore (Moore & Krupat 1971): conformity by authoritarianism category (3) and
# partner status (2), unbalanced, between subjects only; the textbook Type II / III example.
data(Moore, package = "carData")
Moore$id <- factor(seq_len(nrow(Moore)))
report("moore", Moore, "conformity", "id", c("fcategory", "partner.status"), character(0))

# Three between factors, unbalanced (one cell of 1), plus one within factor of 4 levels.
set.seed(20261222)
n <- 30
d3 <- data.frame(id = factor(seq_len(n)),
                 a = factor(sample(c("a1", "a2"), n, replace = TRUE)),
                 b = factor(sample(c("b1", "b2", "b3"), n, replace = TRUE)),
                 c = factor(rep(c("c1", "c2"), length.out = n)))
long <- merge(d3, data.frame(t = factor(paste0("t", 1:4))))
long$y <- round(10 + as.integer(long$a) + 0.5 * as.integer(long$t) * as.integer(long$b) +
                rnorm(nrow(long), sd = 2) + rep(rnorm(n, sd = 3), 4)[as.integer(long$id)], 2)
report("three_between", long, "y", "id", c("a", "b", "c"), c("t"))
