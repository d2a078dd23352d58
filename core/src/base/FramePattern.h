#pragma once
// How the files of an OBJ sequence are named: folder/prefix + zero-padded number + suffix, e.g.
// frames/face_0001.obj. Parsed from patterns like "frames/face_####.obj" or "face_%04d.obj".
#include <filesystem>
#include <optional>
#include <string>

namespace parley {

struct FramePattern {
    std::filesystem::path folder;
    std::string prefix;
    std::string suffix = ".obj";
    int width = 4;  // minimum digits; wider numbers are written in full

    std::string name(long number) const;
    std::string name(long number, int digits) const;
    // The frame number if `filename` is prefix + digits + suffix (any number of digits).
    std::optional<long> match(const std::string& filename) const;
    std::string display() const;  // e.g. "frames/face_####.obj", for messages
};

// A pattern with '#...#' or '%d'/'%0Nd' in the file name; nullopt if there is none. Throws for
// malformed patterns (two placeholders, '%' without 'd').
std::optional<FramePattern> parseFramePattern(const std::string& path);

bool hasObjExtension(const std::string& path);  // case-insensitive ".obj"

}  // namespace parley
