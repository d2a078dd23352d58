#pragma once
// Edit > Preferences: settings that belong to the machine rather than to a project. For now the
// HuBERT weights the hubert encoder loads (training the paper preset, animating with such a
// checkpoint), with a Check that says what would be used or which files to download and where.
#include <QDialog>

#include "settings/HubertWeightsSetting.h"

class QLabel;
class QLineEdit;

namespace parley::widgets {

class PreferencesDialog : public QDialog {
    Q_OBJECT
public:
    explicit PreferencesDialog(QWidget* parent = nullptr);

    QString hubertWeights() const;
    void setHubertWeights(const QString& path);
    HubertWeightsCheck checkHubertWeights();  // runs the check and shows its result
    QString checkResultText() const;

public slots:
    void accept() override;  // stores the settings

signals:
    void hubertWeightsChanged(const QString& path);

private:
    QLineEdit* hubert_;
    QLabel* result_;
};

}  // namespace parley::widgets
