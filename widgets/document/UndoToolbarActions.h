#pragma once
// Undo and Redo for a toolbar: a fixed label ("Undo", "Redo") so the buttons keep their width,
// with what they would undo in the tooltip and the status tip. QUndoStack's own actions carry the
// full text ("Undo Change Export Settings"); on a toolbar every button to their right moved as it
// changed, and the last ones fell off the window. The menu keeps QUndoStack's descriptive actions.
#include <QObject>

class QAction;
class QUndoStack;

namespace parley::widgets {

class UndoToolbarActions : public QObject {
    Q_OBJECT
public:
    UndoToolbarActions(QUndoStack* stack, QObject* parent);
    QAction* undo() const { return undo_; }
    QAction* redo() const { return redo_; }

private:
    void update();
    QUndoStack* stack_;
    QAction *undo_, *redo_;
};

}  // namespace parley::widgets
