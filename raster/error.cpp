#include "raster/error.h"

#include <execinfo.h>

namespace raster {

ContractError::ContractError(const std::string& what) : std::logic_error(what) {
    frame_count_ = backtrace(frames_.data(), static_cast<int>(frames_.size()));
}

}  // namespace raster
