#include "document/UndoToolbarActions.h"

#include <QAction>
#include <QUndoStack>

namespace parley::widgets {

UndoToolbarActions::UndoToolbarActions(QUndoStack* stack, QObject* parent)
    : QObject(parent), stack_(stack), undo_(new QAction(tr("Undo"), this)), redo_(new QAction(tr("Redo"), this)) {
    connect(undo_, &QAction::triggered, stack_, &QUndoStack::undo);
    connect(redo_, &QAction::triggered, stack_, &QUndoStack::redo);
    connect(stack_, &QUndoStack::indexChanged, this, &UndoToolbarActions::update);
    connect(stack_, &QUndoStack::cleanChanged, this, &UndoToolbarActions::update);
    connect(stack_, &QUndoStack::undoTextChanged, this, &UndoToolbarActions::update);
    connect(stack_, &QUndoStack::redoTextChanged, this, &UndoToolbarActions::update);
    update();
}

void UndoToolbarActions::update() {
    auto describe = [](QAction* a, bool can, const QString& verb, const QString& what) {
        a->setEnabled(can);
        const QString tip = can ? tr("%1 %2").arg(verb, what) : tr("Nothing to %1").arg(verb.toLower());
        a->setToolTip(tip);
        a->setStatusTip(tip);
    };
    describe(undo_, stack_->canUndo(), tr("Undo"), stack_->undoText());
    describe(redo_, stack_->canRedo(), tr("Redo"), stack_->redoText());
}

}  // namespace parley::widgets
