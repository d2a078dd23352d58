#include "parley/synth/SentenceComposer.h"

#include <vector>

#include "parley/synth/Random.h"

namespace parley::synth {

namespace {

using Words = std::vector<const char*>;

// Rich in bilabials, labiodentals and rounded vowels, like the sentence bank.
const Words kNames = {"Peter",  "Mabel", "Bob",   "Fiona", "Victor", "Molly", "Paul",   "Wendy", "Ben",  "Martha",
                      "Oliver", "Beth",  "Frank", "Ruth",  "Vivian", "Tom",   "Sophie", "Boris", "Maya", "Hugo"};
const Words kAdjectives = {"big",   "blue",   "warm",  "small",  "purple", "brave", "heavy",
                           "soft",  "famous", "muddy", "bright", "empty",  "old",   "wooden",
                           "funny", "pale",   "busy",  "smooth", "broken", "mellow"};
const Words kNouns = {"map",    "boat",   "pump",     "window",  "violin", "puppy",   "basket",
                      "mirror", "bottle", "umbrella", "pebble",  "wagon",  "feather", "moon",
                      "kettle", "banner", "muffin",   "harbour", "bridge", "ferry"};
const Words kPlurals = {"apples",  "boxes",   "movies",  "photos", "buttons", "pumpkins", "maps",    "shoes",
                        "bubbles", "marbles", "violets", "poems",  "waffles", "balloons", "pillows", "books"};
const Words kVerbsPast = {"bought",   "moved",  "found",   "painted",  "fixed",    "carried", "opened",   "polished",
                          "borrowed", "pushed", "wrapped", "measured", "followed", "bumped",  "improved", "mopped"};
const Words kVerbsBase = {"move", "paint",   "fix",    "carry",   "open",  "polish", "borrow", "push",
                          "wrap", "measure", "follow", "improve", "bring", "phone",  "visit",  "weigh"};
const Words kIntransitive = {"vanished",  "wobbled", "floated", "bounced", "moved",    "popped",
                             "whispered", "paused",  "mumbled", "waved",   "stumbled", "woke up"};
const Words kAdverbs = {"slowly",     "happily",      "very quietly", "bravely",  "smoothly",
                        "by mistake", "with a smile", "at once",      "far away", "on purpose"};
const Words kTimes = {"every morning",    "before supper", "on Monday",     "in the summer",  "after the movie",
                      "before breakfast", "at midnight",   "last February", "by the evening", "most weekends"};
const Words kPlaces = {"by the pool",   "behind the barn",    "near the harbour",    "over the bridge",
                       "in the museum", "under the umbrella", "beside the fountain", "at the bakery",
                       "off the boat",  "up the hill"};
const Words kNumbers = {"two", "five", "seven", "nine", "twelve", "forty", "a few", "many"};

const char* pick(const Words& words, Rng& rng) { return words[std::size_t(rng.index(int(words.size())))]; }

std::string capitalised(std::string s) {
    if (!s.empty() && s[0] >= 'a' && s[0] <= 'z') s[0] = char(s[0] - 'a' + 'A');
    return s;
}

}  // namespace

std::string composeSentence(std::uint64_t seed) {
    Rng rng(seed);
    const std::string a = pick(kAdjectives, rng), n = pick(kNouns, rng), name = pick(kNames, rng);
    switch (rng.index(7)) {
        case 0: return name + " " + pick(kVerbsPast, rng) + " the " + a + " " + n + " " + pick(kPlaces, rng) + ".";
        case 1:
            return capitalised(std::string("the ") + a + " " + n + " " + pick(kIntransitive, rng) + " " +
                               pick(kAdverbs, rng) + " " + pick(kTimes, rng) + ".");
        case 2:
            return std::string("Why did ") + name + " " + pick(kVerbsBase, rng) + " the " + n + " " +
                   pick(kTimes, rng) + "?";
        case 3:
            return std::string("Please ") + pick(kVerbsBase, rng) + " the " + a + " " + n + " " + pick(kPlaces, rng) +
                   ".";
        case 4: {
            std::string other = pick(kNames, rng);
            while (other == name) other = pick(kNames, rng);
            return name + " and " + other + " " + pick(kVerbsPast, rng) + " " + pick(kNumbers, rng) + " " +
                   pick(kPlurals, rng) + " " + pick(kTimes, rng) + ", and then they " + pick(kIntransitive, rng) + " " +
                   pick(kAdverbs, rng) + ".";
        }
        case 5:
            return std::string("I think the ") + n + " was " + a + ", but " + name + " said it was " +
                   pick(kAdjectives, rng) + ".";
        default:
            return std::string("Maybe we could ") + pick(kVerbsBase, rng) + " " + pick(kNumbers, rng) + " " +
                   pick(kPlurals, rng) + " " + pick(kPlaces, rng) + " " + pick(kTimes, rng) + ".";
    }
}

}  // namespace parley::synth
