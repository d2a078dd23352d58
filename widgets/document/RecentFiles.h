#pragma once
// The most recently opened projects, newest first, kept in QSettings.
#include <QObject>
#include <QStringList>

namespace parley::widgets {

class RecentFiles : public QObject {
    Q_OBJECT
public:
    static constexpr int kMaximum = 10;
    explicit RecentFiles(QObject* parent = nullptr);
    QStringList files() const { return files_; }
    void add(const QString& path);
    void remove(const QString& path);
    void clear();

signals:
    void changed();

private:
    void store();
    QStringList files_;
};

}  // namespace parley::widgets
