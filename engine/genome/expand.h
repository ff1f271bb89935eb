#pragma once
// Genotype to phenotype (Shim & Kim §3, Fig. 3; docs/genome.md): copies nodes along edges into a tree of capsules.
#include "genome/genome.h"
#include "sim/body_plan.h"

namespace evo {

// Expands a genome. Attaching follows Fig. 3: the child's start goes to the attach point on
// the parent's axis, then its frame is the parent's turned by θ about z, φ about the
// (turned) y and δ about its own z: R_child = R_parent · Rz(θ) · Ry(φ) · Rz(δ), the ZYZ
// Euler angles. (Reading (c) as the parent's unturned y would make θ and δ the same turn
// about a single axis, so θ would carry no information; ZYZ gives every orientation.)
//
// Sizes: a part's length and radius are its node's values times the product of the edge
// scales on its path from the root (so a recursive tail tapers, as in Sims), clamped to
// Table 1.
//
// A reflected edge also makes a mirror image of the child's whole subtree across the
// parent's local xz-plane; the mirror's motors run mirrored (mirror_sign -1) so the pair
// moves symmetrically. Copies are made breadth first and stop at limits::kMaxLinks.
BodyPlan expand(const Genome& g);

}  // namespace evo
