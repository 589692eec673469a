// The CMOS model's per-pixel loops on flat arrays, in integer fixed point.
// Each is written so that GCC vectorises it (no per-pixel indirection but
// the remap's gather); on x86-64 each is also compiled for AVX2 and picked
// at load time, since the build targets the baseline instruction set.
#pragma once

#include <cstddef>
#include <cstdint>

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define AIBO_CMOS_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define AIBO_CMOS_CLONES
#endif

namespace camera::kernels {

// Bilinear remap of interleaved RGB with the vignetting gain folded into
// the four weights (Q12, summing to gain * 4096); channel gains Q8 unless
// UNIT_GAINS.
template <bool UNIT_GAINS>
AIBO_CMOS_CLONES void Remap(const std::uint8_t* __restrict src, std::size_t stride,
                            const std::int32_t* __restrict offset,
                            const std::uint16_t* __restrict weights, std::size_t pixels,
                            const std::uint32_t gains_q8[3], std::uint8_t* __restrict dst) {
    for (std::size_t i = 0; i < pixels; ++i) {
        const std::uint8_t* p = src + offset[i];
        const std::uint16_t* w = weights + i * 4;
        for (int c = 0; c < 3; ++c) {
            std::uint32_t v =
                p[c] * w[0] + p[c + 3] * w[1] + p[stride + c] * w[2] + p[stride + c + 3] * w[3];
            std::uint32_t o;
            if (UNIT_GAINS) {
                o = (v + 2048) >> 12;
            } else {
                o = (((v + 8) >> 4) * gains_q8[c] + (1u << 15)) >> 16;
            }
            dst[i * 3 + c] = static_cast<std::uint8_t>(o > 255 ? 255 : o);
        }
    }
}

// dst = src * gain, one Q12 gain per byte.
AIBO_CMOS_CLONES inline void Scale(const std::uint8_t* __restrict src,
                                   const std::uint16_t* __restrict gain_q12, std::size_t count,
                                   std::uint8_t* __restrict dst) {
    for (std::size_t i = 0; i < count; ++i) {
        std::uint32_t o = (src[i] * static_cast<std::uint32_t>(gain_q12[i]) + 2048) >> 12;
        dst[i] = static_cast<std::uint8_t>(o > 255 ? 255 : o);
    }
}

// One row of the separable blur, taps 2R+1 with weights summing to 256,
// neighbours `step` bytes apart, for i in [begin, end).
template <int R>
AIBO_CMOS_CLONES void BlurTaps(const std::uint8_t* __restrict src, std::ptrdiff_t step,
                               const std::uint16_t* __restrict w, int begin, int end,
                               std::uint8_t* __restrict dst) {
    for (int i = begin; i < end; ++i) {
        std::uint16_t acc = static_cast<std::uint16_t>(w[R] * src[i] + 128);
        for (int k = 1; k <= R; ++k) {
            acc = static_cast<std::uint16_t>(acc +
                                             w[R + k] * (src[i - k * step] + src[i + k * step]));
        }
        dst[i] = static_cast<std::uint8_t>(acc >> 8);
    }
}

// The vertical pass: rows[k] is the source row at offset k - R.
template <int R>
AIBO_CMOS_CLONES void BlurColumns(const std::uint8_t* const* rows,
                                  const std::uint16_t* __restrict w, int count,
                                  std::uint8_t* __restrict dst) {
    for (int i = 0; i < count; ++i) {
        std::uint16_t acc = static_cast<std::uint16_t>(w[R] * rows[R][i] + 128);
        for (int k = 1; k <= R; ++k) {
            acc = static_cast<std::uint16_t>(acc + w[R + k] * (rows[R - k][i] + rows[R + k][i]));
        }
        dst[i] = static_cast<std::uint8_t>(acc >> 8);
    }
}

// BT.601 full range from interleaved RGB.
AIBO_CMOS_CLONES inline void ToYCrCb(const std::uint8_t* __restrict rgb, std::size_t pixels,
                                     std::uint8_t* __restrict y, std::uint8_t* __restrict cr,
                                     std::uint8_t* __restrict cb) {
    for (std::size_t i = 0; i < pixels; ++i) {
        int r = rgb[i * 3], g = rgb[i * 3 + 1], b = rgb[i * 3 + 2];
        int yq = 77 * r + 150 * g + 29 * b;  // Y * 256
        y[i] = static_cast<std::uint8_t>((yq + 128) >> 8);
        // |R - Y| <= 178.5 and 0.713 * 178.5 < 128: no clamp needed.
        cr[i] = static_cast<std::uint8_t>(128 + ((((r << 8) - yq) * 183 + (1 << 15)) >> 16));
        cb[i] = static_cast<std::uint8_t>(128 + ((((b << 8) - yq) * 144 + (1 << 15)) >> 16));
    }
}

// y += round((z * sigma >> 10) + offset) * gain), z the frame's normals (Q10),
// sigma and offset Q8, gain Q8.
AIBO_CMOS_CLONES inline void AddNoise(const std::int16_t* __restrict z,
                                      const std::uint16_t* __restrict sigma_q8,
                                      const std::int16_t* __restrict offset_q8, int gain_q8,
                                      int count, std::uint8_t* __restrict y) {
    for (int i = 0; i < count; ++i) {
        int e = ((z[i] * static_cast<int>(sigma_q8[i])) >> 10) + offset_q8[i];
        int v = y[i] + ((e * gain_q8 + (1 << 15)) >> 16);
        y[i] = static_cast<std::uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v));
    }
}

}  // namespace camera::kernels
