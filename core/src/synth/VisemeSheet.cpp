#include "parley/synth/VisemeSheet.h"

#include "parley/synth/HeadAppearance.h"

namespace parley::synth {

std::vector<std::pair<std::string, RigControls>> visemePoses() {
    std::vector<std::pair<std::string, RigControls>> poses;
    RigControls c;
    poses.emplace_back("neutral", c);
    c = {};
    c.jawOpen = 0.85, c.lipStretch = 0.15, c.upperLipRaise = 0.2;
    poses.emplace_back("a", c);
    c = {};
    c.jawOpen = 0.3, c.lipRound = 1.0;
    poses.emplace_back("u", c);
    c = {};
    c.jawOpen = 0.15, c.lipPress = 1.0;
    poses.emplace_back("m", c);
    c = {};
    c.jawOpen = 0.18, c.lowerLipTuck = 1.0, c.upperLipRaise = 0.35;
    poses.emplace_back("f", c);
    c = {};
    c.smile = 1.0, c.browRaise = 1.0, c.jawOpen = 0.1;
    poses.emplace_back("smile+brow", c);
    c = {};
    c.blinkLeft = c.blinkRight = 1.0, c.browFrown = 0.5;
    poses.emplace_back("blink", c);
    return poses;
}

render::Image renderVisemeSheet(const HeadModel& head, int tileWidth, int tileHeight) {
    const FaceRig rig(head);
    const auto poses = visemePoses();
    const auto colors = headColors(head);
    render::Image sheet(tileWidth * int(poses.size()), tileHeight * 2, {236, 238, 242});
    for (std::size_t i = 0; i < poses.size(); ++i) {
        const std::vector<float> posed = rig.evaluate(poses[i].second);
        sheet.paste(renderHead(head, posed, tileWidth, tileHeight, 0.0, &colors), int(i) * tileWidth, 0);
        sheet.paste(renderHead(head, posed, tileWidth, tileHeight, 38.0, &colors), int(i) * tileWidth, tileHeight);
    }
    return sheet;
}

}  // namespace parley::synth
