#pragma once
// Errors of the speech area that callers must tell apart (the CLI's message, a test): a type with
// a reason, never a match on message text. The message itself names the file and the problem.
#include "parley/base/Error.h"

namespace parley::speech {

class SpeechError : public Error {
public:
    enum class Reason {
        UnsupportedLanguage,  // no acoustic model installed for the language
        NoSpeech,             // silence, or nothing but noise
        TranscriptMismatch,   // the transcript cannot be aligned to the audio, or aligns badly
        UnknownWords,         // words the pronouncing dictionary does not have
        DecoderFailure        // PocketSphinx itself failed (model files unreadable, ...)
    };
    SpeechError(Reason reason, const std::string& path, const std::string& problem)
        : Error(path, problem), reason_(reason) {}
    Reason reason() const { return reason_; }

private:
    Reason reason_;
};

}  // namespace parley::speech
