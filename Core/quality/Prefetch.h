/// \file Prefetch.h
/// \brief Software prefetch: start loading the cache line at an address before it is used.
///
/// For gathers whose addresses are known well before the data is needed (the next items of a
/// loop, the records of a tet whose id a walk already knows). A no-op where unsupported.
#pragma once

namespace metricalign
{

inline void prefetchLine(const void* address)
{
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(address);
#else
  (void)address;
#endif
}

} // namespace metricalign
