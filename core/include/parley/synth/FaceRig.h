#pragma once
// The facial rig of the procedural head. Controls are in [0, 1] (smile, browRaise and
// mouthAsymmetry/jawSideways may go negative: a frown, a lowered brow, the other side). The jaw
// rotates about a hinge axis with a smooth mask; lip, cheek and brow controls are smooth
// displacement fields; the lids rotate over the eyeball; lip press is a contact: it brings the
// matching upper and lower lip margins together whatever the jaw does, and the lips are never
// allowed to pass through each other.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "parley/synth/ProceduralHead.h"

namespace parley::synth {

struct RigControls {
    double jawOpen = 0;       // 1 = wide open (about 17 degrees)
    double lipRound = 0;      // pucker /u/ /o/ /w/
    double lipStretch = 0;    // spread /i/
    double lipPress = 0;      // bilabial closure /p b m/ (>= 0.7 closes fully)
    double lowerLipTuck = 0;  // lower lip under the upper teeth /f v/
    double upperLipRaise = 0;
    double smile = 0;      // negative: corners down
    double browRaise = 0;  // negative: brows lowered
    double browFrown = 0;  // inner brows together and down
    double blinkLeft = 0, blinkRight = 0;
    double cheekPuff = 0;
    double mouthAsymmetry = 0;  // > 0 the speaker's left side of the mouth moves more
    double jawSideways = 0;     // > 0 towards the speaker's left

    // Every control by name, in a fixed order (for parsing, JSON and tests).
    static const std::vector<std::pair<const char*, double RigControls::*>>& fields();
};

// "jawOpen=0.8,smile=0.3" -> controls; throws parley::Error on unknown names or bad numbers.
RigControls parseRigControls(const std::string& text);

class FaceRig {
public:
    explicit FaceRig(const HeadModel& head);

    // Posed vertex positions in metres (3N floats), the template's layout.
    std::vector<float> evaluate(const RigControls& controls) const;
    void evaluate(const RigControls& controls, float* out) const;

    const HeadModel& head() const { return head_; }
    static constexpr double kMaxJawDegrees = 17.0;

private:
    struct Field {  // a sparse displacement field (cm at control = 1)
        std::vector<std::uint32_t> vertex;
        std::vector<Vec3> offset;
        bool sided = false;  // scaled by the mouth asymmetry
    };
    struct LidPart {  // a vertex the blink rotates about its eye's horizontal axis
        std::uint32_t vertex;
        int eye;
        double angle;      // rotation (rad) at full blink for lid and skin vertices
        double restAngle;  // eyeball sheet: its elevation on the eyeball
        int column;        // index into the eye's lid lists, for the sheet
        bool sheet;
        Vec3 correction;  // lid margins: what rotation alone leaves between them at full blink
    };
    struct ClosurePart {  // a vertex the lip contact moves with its column's gap
        std::uint32_t vertex;
        std::uint32_t column;  // index into upperLip/lowerLip
        double share;          // signed fraction of the gap (upper > 0, lower < 0)
    };

    const HeadModel& head_;
    std::vector<Field> fields_;  // parallel to the linear controls, see evaluate()
    std::vector<double> jawWeight_, side_;
    std::vector<ClosurePart> closure_;
    std::vector<LidPart> lids_;
    std::array<std::vector<double>, 2> upperLidTarget_, lowerLidTarget_;  // elevation (rad) per lid column

    void buildFields();
    void buildClosure();
    void buildLids();
};

}  // namespace parley::synth
