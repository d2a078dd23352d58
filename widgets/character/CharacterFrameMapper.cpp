#include "character/CharacterFrameMapper.h"

namespace parley::widgets {

std::shared_ptr<const FrameMapper> frameMapperFor(std::shared_ptr<const parley::character::CharacterBinding> binding) {
    if (!binding) return nullptr;
    auto mapper = std::make_shared<FrameMapper>();
    mapper->sourceVertices = binding->sourceVertexCount();
    mapper->map = [binding](const float* source, float* target) { binding->transferFrame(source, target); };
    return mapper;
}

}  // namespace parley::widgets
