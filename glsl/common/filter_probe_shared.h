// glsl/common/filter_probe.comp's bindings (tests/gpu/test_texture_filter.cpp).
#ifndef MEDUSA_FILTER_PROBE_SHARED_H
#define MEDUSA_FILTER_PROBE_SHARED_H

#define FILTER_PROBE_BINDING_TRILINEAR 0    // the test texture through a trilinear sampler
#define FILTER_PROBE_BINDING_ANISOTROPIC 1  // the same texture through the anisotropic sampler
#define FILTER_PROBE_BINDING_CASES 2        // uniform buffer: the footprints
#define FILTER_PROBE_BINDING_RESULT 3       // RGBA32F, one texel per footprint
#define FILTER_PROBE_MAX_CASES 256
#define FILTER_PROBE_SUBSAMPLES 48

#endif
