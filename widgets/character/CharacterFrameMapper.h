#pragma once
// A viewport FrameMapper that carries frames of the model's topology onto a bound character
// (CharacterBinding::transferFrame), keeping the binding alive as long as a view uses it.
#include <memory>

#include "parley/character/CharacterBinding.h"
#include "viewport/Viewport.h"

namespace parley::widgets {

std::shared_ptr<const FrameMapper> frameMapperFor(std::shared_ptr<const parley::character::CharacterBinding> binding);

}  // namespace parley::widgets
