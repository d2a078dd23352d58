#pragma once
// Builds a Dataset from a folder: finds the layout, pairs audio with vertex files, loads the
// templates and masks, decides the kind and the splits. Dataset::open is its only caller.
#include <filesystem>
#include <string>
#include <vector>

#include "base/DatasetManifest.h"
#include "parley/base/Dataset.h"

namespace parley {

class DatasetLoader {
public:
    DatasetLoader(const std::string& root, const DatasetOptions& options);
    Dataset load();

private:
    std::filesystem::path root_;
    DatasetOptions options_;
    Dataset data_;

    void loadFaceFormerLayout();
    void loadPerSubjectLayout();
    void loadFaceFormerTemplates();
    void adoptTopology();
    void checkVertexCounts();
    void decideKind();
    void loadMasks();
    void addMask(const std::string& name, VertexIndices indices, const std::string& source);
    std::string relative(const std::filesystem::path& p) const;
};

}  // namespace parley
