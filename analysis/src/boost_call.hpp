#pragma once

// Every Boost.Math call in analysis/ goes through boostCall, so a Boost error (its default
// policy throws std::domain_error, std::overflow_error, evaluation_error or rounding_error)
// reaches the user as a DomainError naming the computation, never as an unknown exception.

#include "depthcue/core/error.hpp"

#include <boost/math/policies/error_handling.hpp>
#include <fmt/format.h>
#include <stdexcept>
#include <string_view>
#include <utility>

namespace depthcue::analysis::detail {

// Runs `compute()`; a Boost error becomes DomainError("CONTEXT: cannot be computed (REASON)").
// `context` names the computation and its arguments, e.g. "t distribution: quantile at
// p = 0.975 with df = 1e-300".
template <typename Compute>
auto boostCall(std::string_view context, Compute&& compute) -> decltype(compute()) {
  auto fail = [&](const char* kind, const std::exception& e) {
    return DomainError(fmt::format("{}: cannot be computed ({}: {})", context, kind, e.what()));
  };
  try {
    return std::forward<Compute>(compute)();
  } catch (const depthcue::Error&) {
    throw; // already ours, with its own message
  } catch (const boost::math::rounding_error& e) {
    throw fail("rounding error", e);
  } catch (const boost::math::evaluation_error& e) {
    throw fail("evaluation error", e);
  } catch (const std::overflow_error& e) {
    throw fail("overflow", e);
  } catch (const std::domain_error& e) {
    throw fail("domain error", e);
  }
}

} // namespace depthcue::analysis::detail
