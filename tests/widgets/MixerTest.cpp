// From mixer weights to the style statistics the model decodes with: zero weights drop out,
// the rest are mixed as a weighted mean; the panel's sliders edit the document.
#include <QSlider>
#include <QToolButton>
#include <gtest/gtest.h>

#include "document/ProjectDocument.h"
#include "engine/StyleMixing.h"
#include "mixer/MixerPanel.h"
#include "parley/model/Animator.h"

using namespace parley::widgets;
using parley::model::StyleStats;

namespace {
StyleEntry entry(const QString& id, double w) {
    StyleEntry e;
    e.id = id;
    e.name = id;
    e.path = QStringLiteral("/x/") + id + QStringLiteral(".npy");
    e.weight = w;
    return e;
}
StyleStats stats(float sigma, float mu) { return StyleStats{std::vector<float>(4, sigma), std::vector<float>(4, mu)}; }
}  // namespace

TEST(StyleMixing, ZeroWeightsDropOut) {
    const QVector<StyleEntry> mix = {entry(QStringLiteral("a"), 1.0), entry(QStringLiteral("b"), 0.0),
                                     entry(QStringLiteral("c"), 2.0)};
    QStringList looked;
    const auto styles = weightedStyles(mix, [&](const StyleEntry& e) {
        looked << e.id;
        return stats(1.f, 0.f);
    });
    ASSERT_EQ(styles.size(), 2u);
    EXPECT_EQ(looked, (QStringList{QStringLiteral("a"), QStringLiteral("c")}));  // "b" is never even loaded
    EXPECT_FLOAT_EQ(styles[1].weight, 2.f);
}

TEST(StyleMixing, WeightsBecomeTheWeightedMeanOfStyles) {
    ProjectDocument doc;
    doc.addStyleClips(
        {entry(QStringLiteral("calm"), 1.0), entry(QStringLiteral("lively"), 1.0), entry(QStringLiteral("off"), 1.0)});
    doc.setStyleWeight(1, 3.0);
    doc.setStyleWeight(2, 0.0);
    const std::map<QString, StyleStats> library = {{QStringLiteral("calm"), stats(0.5f, -1.f)},
                                                   {QStringLiteral("lively"), stats(1.5f, 3.f)},
                                                   {QStringLiteral("off"), stats(9.f, 9.f)}};
    const auto styles = weightedStyles(doc.state().styleMix, [&](const StyleEntry& e) { return library.at(e.id); });
    const StyleStats mixed = parley::model::Animator::mix(styles);
    ASSERT_EQ(mixed.sigma.size(), 4u);
    for (std::size_t c = 0; c < 4; ++c) {
        EXPECT_NEAR(mixed.sigma[c], (0.5 * 1 + 1.5 * 3) / 4, 1e-5);
        EXPECT_NEAR(mixed.mu[c], (-1.0 * 1 + 3.0 * 3) / 4, 1e-5);
    }
    // Solo picks one clip's statistics exactly.
    doc.soloStyleClip(0);
    const StyleStats solo = parley::model::Animator::mix(
        weightedStyles(doc.state().styleMix, [&](const StyleEntry& e) { return library.at(e.id); }));
    EXPECT_NEAR(solo.sigma[0], 0.5, 1e-6);
    EXPECT_NEAR(solo.mu[3], -1.0, 1e-6);
}

TEST(MixerPanel, SlidersSoloAndRemoveEditTheDocument) {
    ProjectDocument doc;
    MixerPanel panel(&doc);
    doc.addStyleClips({entry(QStringLiteral("a"), 1.0), entry(QStringLiteral("b"), 1.0)});
    QList<QSlider*> sliders = panel.findChildren<QSlider*>(QStringLiteral("weight"));
    ASSERT_EQ(sliders.size(), 2);
    EXPECT_EQ(sliders[0]->value(), 100);  // weight 1.0 shown as 100
    const int steps = doc.undoStack()->count();
    sliders[1]->setValue(60);
    sliders[1]->setValue(40);
    EXPECT_DOUBLE_EQ(doc.state().styleMix[1].weight, 0.4);
    EXPECT_EQ(doc.undoStack()->count(), steps + 1);  // one drag, one undo step

    doc.undoStack()->undo();  // the panel follows the document
    EXPECT_EQ(sliders[1]->value(), 100);

    QToolButton* soloB = nullptr;
    QToolButton* removeA = nullptr;
    int seen = 0;
    for (QToolButton* b : panel.findChildren<QToolButton*>()) {
        if (b->text() == QStringLiteral("S") && seen++ == 1) soloB = b;
        if (b->text() != QStringLiteral("S") && !removeA) removeA = b;
    }
    ASSERT_TRUE(soloB && removeA);
    soloB->click();
    EXPECT_DOUBLE_EQ(doc.state().styleMix[0].weight, 0.0);
    EXPECT_DOUBLE_EQ(doc.state().styleMix[1].weight, 1.0);
    removeA->click();
    ASSERT_EQ(doc.state().styleMix.size(), 1);
    EXPECT_EQ(doc.state().styleMix[0].id, QStringLiteral("b"));
    EXPECT_EQ(panel.findChildren<QSlider*>(QStringLiteral("weight")).size(), 1);
}
