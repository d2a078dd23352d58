#pragma once
// Whether a file can drive the project before it replaces the working one: an audio file must be
// readable audio of some length, a template mesh must have faces (or borrow the procedural head's)
// and the model's vertex count. Each answer is the problem in words, empty when the file is fine,
// so a bad file is refused with its reason while the document keeps the good one.
#include <QString>
#include <cstddef>

namespace parley::widgets {

class InputFileCheck {
public:
    static QString audioProblem(const QString& path);
    // `modelVertices`: the loaded model's vertex count, 0 without a model. `fallbackVertices`: the
    // vertex count of the head whose faces a face-less mesh borrows (0: none).
    static QString templateProblem(const QString& path, std::size_t modelVertices, std::size_t fallbackVertices = 0);
};

}  // namespace parley::widgets
