# ranger's side of rf_compare.sh: median fit time on one CSV (label,
# f0..f583), single-threaded. Debian r-cran-ranger.
# usage: Rscript rf_ranger.R FILE.csv TREES REPEATS [permutation]
suppressMessages(library(ranger))
args <- commandArgs(trailingOnly = TRUE)
path <- args[1]
trees <- as.integer(args[2])
repeats <- as.integer(args[3])
importance <- if (length(args) >= 4) args[4] else "none"
data <- read.csv(path)
data$label <- factor(data$label)
mtry <- floor(sqrt(ncol(data) - 1))
seconds <- numeric(repeats)
for (r in seq_len(repeats)) {
  start <- proc.time()[["elapsed"]]
  # ranger's defaults for classification are Breiman's forest (bootstrap,
  # Gini, unlimited depth); min.node.size = 1 and mtry spelled out. It also
  # computes the out-of-bag error, as it always does.
  forest <- ranger(dependent.variable.name = "label", data = data, num.trees = trees, mtry = mtry,
                   min.node.size = 1, num.threads = 1, seed = r, importance = importance, verbose = FALSE)
  seconds[r] <- proc.time()[["elapsed"]] - start
}
cat(sprintf("%.4f\n", sort(seconds)[(repeats %/% 2) + 1]))
