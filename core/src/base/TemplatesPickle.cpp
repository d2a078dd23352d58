// FaceFormer's templates.pkl: {subject: float64 ndarray (N, 3)}. Strict on purpose: a pickle of
// any other shape is almost certainly the wrong file, and saying so beats training on garbage.
#include <cmath>

#include "base/NumpyPickle.h"
#include "parley/base/Dataset.h"
#include "parley/base/Error.h"

namespace parley {

std::map<std::string, std::vector<float>> readTemplatesPickle(const std::string& path) {
    std::map<std::string, std::vector<float>> templates;
    for (const auto& [subject, array] : pickle::readArrayDict(path)) {
        if (array.kind != 'f' || array.shape.size() != 2 || array.shape[1] != 3 || array.shape[0] == 0)
            throw Error(path, "template '" + subject + "': expected a float array of shape (N, 3), found " +
                                  array.dtypeName() + " array of shape " + array.shapeText());
        const std::vector<double> values = array.toDoubles();
        std::vector<float> positions(values.size());
        for (std::size_t i = 0; i < values.size(); ++i) {
            if (!std::isfinite(values[i]))
                throw Error(path, "template '" + subject + "': vertex " + std::to_string(i / 3) + " is not finite");
            positions[i] = static_cast<float>(values[i]);
        }
        templates[subject] = std::move(positions);
    }
    if (templates.empty()) throw Error(path, "the templates dict is empty");
    return templates;
}

}  // namespace parley
