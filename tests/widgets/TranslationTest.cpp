// Texts the user reads that are built away from a QObject go through translation with the
// context lupdate files them under: the undo steps' names and the export formats' labels.
#include <QComboBox>
#include <QCoreApplication>
#include <QSet>
#include <QTranslator>
#include <QUndoStack>
#include <gtest/gtest.h>

#include "QtTestEnvironment.h"
#include "document/ProjectDocument.h"
#include "export/ExportDialog.h"

using namespace parley::widgets;

namespace {
// Wraps every text it is asked for in «», and remembers the context it was asked in.
class MarkingTranslator : public QTranslator {
public:
    QString translate(const char* context, const char* source, const char*, int) const override {
        asked.insert(QString::fromUtf8(context) + QLatin1Char('|') + QString::fromUtf8(source));
        return QStringLiteral("«") + QString::fromUtf8(source) + QStringLiteral("»");
    }
    bool isEmpty() const override { return false; }
    mutable QSet<QString> asked;
};

struct Installed {
    explicit Installed(QTranslator* t) : t_(t) { QCoreApplication::installTranslator(t_); }
    ~Installed() { QCoreApplication::removeTranslator(t_); }
    QTranslator* t_;
};
}  // namespace

TEST(Translation, UndoStepNamesAreTranslated) {
    MarkingTranslator translator;
    const Installed installed(&translator);
    ProjectDocument doc;
    doc.setAudioPath(QStringLiteral("/x/line.wav"));
    EXPECT_EQ(doc.undoStack()->text(0), QStringLiteral("««Set Audio» line.wav»"));
    EXPECT_TRUE(translator.asked.contains(QStringLiteral("SetPathCommand|Set Audio")));
    StyleEntry a;
    a.id = a.name = QStringLiteral("a");
    StyleEntry b = a;
    b.id = b.name = QStringLiteral("b");
    doc.addStyleClips({a, b});
    EXPECT_EQ(doc.undoStack()->text(1), QStringLiteral("«Add 2 Style Clips»"));  // %n filled in after translation
    doc.removeStyleClip(0);
    EXPECT_EQ(doc.undoStack()->text(2), QStringLiteral("«Remove Style Clip a»"));
}

TEST(Translation, ExportFormatLabelsAreTranslatedInTheDialogsContext) {
    MarkingTranslator translator;
    const Installed installed(&translator);
    ProjectDocument doc;
    ExportDialog dialog(&doc, nullptr, nullptr);
    auto* format = dialog.findChild<QComboBox*>();
    ASSERT_NE(format, nullptr);
    EXPECT_EQ(format->itemText(1), QStringLiteral("«PC2 point cache (Blender Mesh Cache, 3ds Max, Houdini)»"));
    EXPECT_EQ(format->itemData(1).toString(), QStringLiteral("pc2"));  // the key stays untranslated
    EXPECT_TRUE(translator.asked.contains(QStringLiteral("parley::widgets::ExportDialog|NumPy .npy (T, 3N) float32")));
}
