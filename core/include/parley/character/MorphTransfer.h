#pragma once
// Blend shapes of the model's topology carried onto a character's, for the glTF export. The
// binding's surface part is linear in the template displacement (target vertex = rest +
// falloff x sum_k barycentric_k x sR d_k), so each target transfers exactly as a frame would.
// Two parts of the per-frame transfer are not linear and are approximated:
//  * the normal-offset term (vertices a little off the template's surface keep their distance
//    along the turning normal) is left out: it is second order for the small offsets a fit
//    leaves, and a blend shape cannot express it;
//  * the jaw parts (lower teeth, tongue) follow the chin's rigid motion, a rotation fitted per
//    frame; the blend shape uses its linearisation about the rest pose (the small-rotation rigid
//    fit, linear in the displacements) or, with JawMorph::Rest, leaves them at rest.
// Head-rigid parts (eyeballs, upper teeth) and vertices faded to rest do not move, as per frame.
#include "parley/base/BlendShapes.h"
#include "parley/character/CharacterBinding.h"

namespace parley::character {

enum class JawMorph { Linearised, Rest };

// `shapes` in the binding's source topology (its sourceVertexCount()); the result has the same
// names and the target's vertex count. Throws parley::Error when the vertex counts differ.
BlendShapes transferBlendShapes(const CharacterBinding& binding, const BlendShapes& shapes,
                                JawMorph jaw = JawMorph::Linearised);

}  // namespace parley::character
