#pragma once
// Scores carried over to an offspring whose body is one already simulated. Variation often
// changes only genes the body does not express (a node past the recursion limit, a control
// point beyond N, a phase gene with phase offsets off), so in paper-scale runs a tenth (open
// ends) to a third (the default water) of the offspring grow exactly the body of an
// individual of the previous generation (measured: docs/stage1.md). The simulation is
// deterministic, so the earlier score is the score; only the quarter-time cut-off, whose threshold changes from
// generation to generation, has to be replayed. Reusing changes no result, bit for bit.
#include <string>

#include "evolve/swim_fitness.h"
#include "sim/body_plan.h"

namespace evo {

// Everything of `plan` a simulation reads, as bytes: equal keys, equal simulations. (Bit
// patterns, so 0.0 and -0.0 differ: that only costs a missed reuse.)
std::string phenotype_key(const BodyPlan& plan);

// The score the same body would get under `trial`, told from `earlier`, a run of it under the
// same trial with another cut-off threshold. False when only a simulation can tell (the
// earlier run was cut off and this threshold would let it go on, or it lacks check_fitness).
bool rescore(const SwimScore& earlier, const SwimTrial& trial, SwimScore* out);

}  // namespace evo
