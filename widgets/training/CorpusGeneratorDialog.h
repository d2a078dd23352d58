#pragma once
// "Generate synthetic corpus": the options of `parley-cli synth` (folder, speakers, sentences,
// seed, text source, languages for the sentence bank) in a small dialog. Generation runs on a
// CorpusJob with progress and cancel; on success the dialog emits corpusGenerated and closes,
// on failure a message box names the folder and the problem.
#include <QDialog>
#include <QMap>

#include "parley/synth/CorpusGenerator.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace parley::widgets {

class CorpusJob;

class CorpusGeneratorDialog : public QDialog {
    Q_OBJECT
public:
    explicit CorpusGeneratorDialog(QWidget* parent = nullptr);

    void setOptions(const parley::synth::CorpusOptions& options);
    parley::synth::CorpusOptions options() const;
    CorpusJob* job() const { return job_; }
    QString lastError() const { return lastError_; }
    QString statusText() const;

    void startGeneration();
    void cancelGeneration();

    static QString defaultOutputFolder();

signals:
    void corpusGenerated(const QString& folder);

public slots:
    void reject() override;  // while generating: cancels instead of closing

private:
    void setRunning(bool running);
    void fail(const QString& folder, const QString& message);
    void updateLanguageChoice();

    CorpusJob* job_;
    QLineEdit* folder_;
    QSpinBox *speakers_, *sentences_, *seed_;
    QComboBox* text_;
    QMap<QString, QCheckBox*> languages_;
    QWidget* languageRow_;
    QProgressBar* progress_;
    QLabel* status_;
    QPushButton *generate_, *close_, *browse_;
    QString lastError_;
};

}  // namespace parley::widgets
