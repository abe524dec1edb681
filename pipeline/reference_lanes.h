// A scope in which draws take the reference lane instantiation (one 2×2 quad per call) or the
// wide one: sets set_reference_lanes (pipeline/fragment_stage.h) for the lifetime of the object
// and restores the value it had before. The flag is read when a draw is recorded.
#pragma once

#include "pipeline/fragment_stage.h"

namespace rk {

class ReferenceLanes {
public:
    explicit ReferenceLanes(bool on = true) : previous_(reference_lanes()) { set_reference_lanes(on); }
    ~ReferenceLanes() { set_reference_lanes(previous_); }
    ReferenceLanes(const ReferenceLanes&) = delete;
    ReferenceLanes& operator=(const ReferenceLanes&) = delete;

private:
    bool previous_;
};

}  // namespace rk
