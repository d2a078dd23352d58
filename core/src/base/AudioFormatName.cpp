#include "base/AudioFormatName.h"

#include <sndfile.h>

namespace parley {
namespace {

std::string containerName(int major) {
    switch (major) {
        case SF_FORMAT_WAV: return "WAV";
        case SF_FORMAT_WAVEX: return "WAV (extensible)";
        case SF_FORMAT_RF64: return "RF64";
        case SF_FORMAT_W64: return "Wave64";
        case SF_FORMAT_AIFF: return "AIFF";
        case SF_FORMAT_AU: return "AU";
        case SF_FORMAT_CAF: return "CAF";
        case SF_FORMAT_FLAC: return "FLAC";
        case SF_FORMAT_OGG: return "Ogg";
        case SF_FORMAT_MPEG: return "MPEG";
        case SF_FORMAT_RAW: return "raw";
        default: {
            SF_FORMAT_INFO info{};
            info.format = major;
            if (sf_command(nullptr, SFC_GET_FORMAT_INFO, &info, sizeof info) == 0 && info.name) return info.name;
            return "audio";
        }
    }
}

std::string encodingName(int subtype) {
    switch (subtype) {
        case SF_FORMAT_PCM_S8:
        case SF_FORMAT_PCM_U8: return "PCM 8-bit";
        case SF_FORMAT_PCM_16: return "PCM 16-bit";
        case SF_FORMAT_PCM_24: return "PCM 24-bit";
        case SF_FORMAT_PCM_32: return "PCM 32-bit";
        case SF_FORMAT_FLOAT: return "float 32-bit";
        case SF_FORMAT_DOUBLE: return "float 64-bit";
        case SF_FORMAT_ULAW: return "u-law";
        case SF_FORMAT_ALAW: return "A-law";
        case SF_FORMAT_IMA_ADPCM: return "IMA ADPCM";
        case SF_FORMAT_MS_ADPCM: return "MS ADPCM";
        case SF_FORMAT_VORBIS: return "Vorbis";
        case SF_FORMAT_OPUS: return "Opus";
        case SF_FORMAT_MPEG_LAYER_I: return "Layer I";
        case SF_FORMAT_MPEG_LAYER_II: return "Layer II";
        case SF_FORMAT_MPEG_LAYER_III: return "Layer III";
        default: {
            SF_FORMAT_INFO info{};
            info.format = subtype;
            if (sf_command(nullptr, SFC_GET_FORMAT_INFO, &info, sizeof info) == 0 && info.name) return info.name;
            return {};
        }
    }
}

}  // namespace

std::string audioFormatName(int sndfileFormat) {
    const int major = sndfileFormat & SF_FORMAT_TYPEMASK;
    const int subtype = sndfileFormat & SF_FORMAT_SUBMASK;
    if (major == SF_FORMAT_MPEG && subtype == SF_FORMAT_MPEG_LAYER_III) return "MP3";
    if (major == SF_FORMAT_FLAC) {
        const std::string enc = encodingName(subtype);  // "PCM 16-bit" -> "FLAC 16-bit"
        return enc.rfind("PCM ", 0) == 0 ? "FLAC " + enc.substr(4) : "FLAC";
    }
    const std::string enc = encodingName(subtype);
    return enc.empty() ? containerName(major) : containerName(major) + " " + enc;
}

}  // namespace parley
