#include "ResourcePaths.h"

#include <cstdlib>
#include <filesystem>

#include "parley/model/Animator.h"

namespace parley::cli {

namespace fs = std::filesystem;

std::vector<std::string> resourceSearchDirs() {
    std::vector<std::string> dirs;
    if (const char* env = std::getenv("PARLEY_RESOURCE_DIR")) dirs.push_back(env);
    dirs.push_back(PARLEY_RESOURCE_DIR);
    dirs.push_back(PARLEY_INSTALLED_RESOURCE_DIR);
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path dir = exe.parent_path();
        dirs.push_back((dir / "resources").string());
        dirs.push_back((dir / ".." / "share" / "parley").string());
        dirs.push_back((dir / ".." / "resources").string());
    }
    return dirs;
}

std::string defaultModelPath() { return model::findDefaultModel(resourceSearchDirs()); }

}  // namespace parley::cli
