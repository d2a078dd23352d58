// The one list of audio suffixes: what file dialogs offer, drops accept and dataset folders pick up.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>

#include "parley/base/AudioFileTypes.h"

namespace {

TEST(AudioFileTypes, SuffixesAreLowerCaseWithoutDotsAndCoverWhatLibsndfileReads) {
    const auto& suffixes = parley::audioFileSuffixes();
    for (const char* expected : {"wav", "flac", "ogg", "opus", "mp3", "aiff"})
        EXPECT_NE(std::find(suffixes.begin(), suffixes.end(), expected), suffixes.end()) << expected;
    for (const auto& s : suffixes) {
        EXPECT_EQ(s.find('.'), std::string::npos) << s;
        EXPECT_TRUE(std::none_of(s.begin(), s.end(), [](unsigned char c) { return std::isupper(c); })) << s;
    }
}

TEST(AudioFileTypes, NamesAreMatchedBySuffixInAnyCase) {
    EXPECT_TRUE(parley::hasAudioFileSuffix("/takes/Line 01.WAV"));
    EXPECT_TRUE(parley::hasAudioFileSuffix("voice.Flac"));
    EXPECT_TRUE(parley::hasAudioFileSuffix("a.b.mp3"));
    EXPECT_FALSE(parley::hasAudioFileSuffix("face.obj"));
    EXPECT_FALSE(parley::hasAudioFileSuffix("wav"));  // a name, not a suffix
    EXPECT_FALSE(parley::hasAudioFileSuffix("clip.wav.txt"));
    EXPECT_FALSE(parley::hasAudioFileSuffix("folder/."));
}

}  // namespace
