// The memory cap of a run (--max-memory, SPEC section 4's exit 3): a solve stops with a
// ResourceError when what it accounts for, or the process's resident set, reaches the cap, so
// that it ends with a message before the operating system kills it.
#pragma once

#include <cstdint>
#include <string>

namespace strad {

// The machine's physical memory and this process's resident set now, in bytes (0 when the
// system does not say).
uint64_t physicalMemoryBytes();
uint64_t residentSetBytes();

// The default cap: 80 % of physical memory. The rest is left to the system, and to what a
// solve allocates between two checks (one round of refinement: its new links and elements).
uint64_t defaultMemoryCap();

// Estimates below this (of the inputs, JSON documents and OBJ files, as they are read, and of
// the report's object radiosity) are not checked: those of strad's own scenes, reports and
// references are, and the resident set's check would stop them under a cap meant for the
// solve that comes after.
inline constexpr uint64_t kUncheckedEstimateBytes = uint64_t(1) << 20;

// "1.5 GiB", "300 MiB", "12 KiB", "512 bytes".
std::string formatBytes(uint64_t bytes);

// Throws ResourceError when `capBytes` is not 0 and `accountedBytes` (what `what` names) or the
// resident set has reached it.
void enforceMemoryCap(uint64_t capBytes, uint64_t accountedBytes, const std::string& what);

}  // namespace strad
