#pragma once
// A state between two states, and a state carried back along its velocity:
// how samples are placed between a filter's states and how the smoothed
// trajectory is scored at the truth's instants.

#include "sf/fused_state.hpp"

namespace sf {

/// Interpolates two states at t (t0 ≤ t ≤ t1): position and velocity linearly,
/// attitude by slerp, covariance linearly; status the union of both.
FusedState interpolate_states(const FusedState& a, const FusedState& b, TimeNs t_ns);

/// `s` carried back to t ≤ s.t_ns at its own velocity, the position covariance grown
/// by the velocity's (J P Jᵀ with ∂p/∂v = −dt).
FusedState carried_back(const FusedState& s, TimeNs t_ns);

}  // namespace sf
