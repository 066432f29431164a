#pragma once

// `depthcue bench analyze --case rm-anova|glmm`: the within-subject models on a generated
// trial file, timed, with R (afex / lme4) run on the same file as the peer where Rscript is
// installed.

#include "depthcue/app/command.hpp"

namespace depthcue::app {

enum class ModelCase { RmAnova, Glmm };

int runModelBench(Streams& io, ModelCase which, long long rows, long long subjects,
                  long long repeats, bool peer);

} // namespace depthcue::app
