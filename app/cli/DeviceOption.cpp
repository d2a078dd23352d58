#include "DeviceOption.h"

#include "parley/base/Error.h"
#include "parley/model/Device.h"
#include "parley/model/Distributed.h"

namespace parley::cli {

std::string deviceOption(Arguments& args) {
    const std::string choice = args.option("device", "auto");
    try {
        parley::model::resolveDevice(choice, parley::model::distributedFromEnvironment().localRank);
    } catch (const Error& e) {
        std::string why = e.what();
        const std::string own = "device '" + choice + "': ";
        if (why.rfind(own, 0) == 0) why = why.substr(own.size());
        throw Error("--device " + choice + ": " + why);
    }
    return choice;
}

}  // namespace parley::cli
