// Contract violations inside raster/ (a pixel outside its image, say). They are programmer errors, not bad
// input: they carry the call stack where they were raised so that the application can log it.
#pragma once

#include <array>
#include <stdexcept>
#include <string>

namespace raster {

class ContractError : public std::logic_error {
public:
    explicit ContractError(const std::string& what);
    // Return addresses captured when the error was raised (glibc backtrace); app/ turns them into a log.
    const void* const* frames() const { return frames_.data(); }
    int frame_count() const { return frame_count_; }

private:
    std::array<void*, 64> frames_{};
    int frame_count_ = 0;
};

}  // namespace raster
