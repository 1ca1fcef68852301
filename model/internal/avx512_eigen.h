#pragma once
// Internal to model/: Eigen for the files built with AVX-512 flags (*_avx512.cpp),
// which include nothing else. Eigen's few non-template helpers are inline
// functions that every file using Eigen also emits; the linker keeps one copy,
// which could be an AVX-512 build and then run on a CPU without it. Renamed
// here, they stay these files' own (tests/check_avx512_symbols.sh checks that
// no other symbol is shared with the rest of the program).
#define queryCacheSizes modescope_avx512_queryCacheSizes
#define queryCacheSizes_intel modescope_avx512_queryCacheSizes_intel
#define queryCacheSizes_amd modescope_avx512_queryCacheSizes_amd
#define queryL1CacheSize modescope_avx512_queryL1CacheSize
#define queryTopLevelCacheSize modescope_avx512_queryTopLevelCacheSize
#define manage_caching_sizes modescope_avx512_manage_caching_sizes
#define throw_std_bad_alloc modescope_avx512_throw_std_bad_alloc
#include <Eigen/Cholesky>
#include <Eigen/Core>
