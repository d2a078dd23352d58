#pragma once
// Where live audio comes from: a microphone (MicrophoneInput) or a file played at real time
// (FileInput), behind one interface so the live session and its tests cannot tell them apart.
// Audio is delivered as 16 kHz mono floats, on the GUI thread.
#include <QObject>
#include <QString>
#include <vector>

namespace parley::widgets {

class LiveAudioInput : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;
    ~LiveAudioInput() override = default;
    virtual void start() = 0;  // emits failed() when it cannot
    virtual void stop() = 0;
    virtual QString description() const = 0;

signals:
    void samples(const std::vector<float>& mono16k);
    void ended();                         // a file's end; a device never ends by itself
    void failed(const QString& message);  // could not start, or the device went away
};

}  // namespace parley::widgets
