#pragma once
// The style mixer: one row per reference clip in the document's mix with a weight slider, its
// normalised share, solo and remove; reset sets all weights back to 1. Clips are dropped here
// from the library. Every change is a document edit; the engine re-decodes from cached features.
#include <QWidget>

#include "document/ProjectDocument.h"

class QLabel;
class QVBoxLayout;

namespace parley::widgets {

class StyleMixModel;

class MixerPanel : public QWidget {
    Q_OBJECT
public:
    explicit MixerPanel(ProjectDocument* document, QWidget* parent = nullptr);
    StyleMixModel* model() const { return model_; }

public slots:
    void setLatency(double milliseconds);

protected:
    void dragEnterEvent(QDragEnterEvent* e) override;
    void dragMoveEvent(QDragMoveEvent* e) override;
    void dropEvent(QDropEvent* e) override;

private:
    void rebuild();
    void refreshValues();
    ProjectDocument* doc_;
    StyleMixModel* model_;
    QVBoxLayout* rows_;
    QWidget* rowsHost_;
    QLabel* hint_;
    QLabel* latency_;
    bool updating_ = false;
};

}  // namespace parley::widgets
