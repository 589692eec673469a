// The CMOS model's per-pixel loops on flat arrays, in integer fixed point.
// Each is written so that GCC vectorises it (no per-pixel indirection but
// the remap's gather); on x86-64 each is also compiled for AVX2 and picked
// at load time, since the build targets the baseline instruction set.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#define AIBO_CMOS_SSE41 1
#endif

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

#ifdef AIBO_CMOS_SSE41
// Remap with SSE4.1: one pixel per step, its two source pairs shuffled to
// 16-bit lanes and weighted with pmaddwd. The gather is what costs, so this
// is about twice the scalar loop. Pixels whose 8-byte loads would pass the
// end of the source, and the last pixel (its 4-byte store would), go
// through the scalar loop.
__attribute__((target("sse4.1"))) inline void RemapSse41(
    const std::uint8_t* __restrict src, std::size_t src_size, std::size_t stride,
    const std::int32_t* __restrict offset, const std::uint16_t* __restrict weights,
    std::size_t pixels, const std::uint32_t gains_q8[3], bool unit, std::uint8_t* __restrict dst) {
    const __m128i shuffle = _mm_setr_epi8(0, -1, 3, -1, 1, -1, 4, -1, 2, -1, 5, -1, -1, -1, -1, -1);
    const __m128i round12 = _mm_set1_epi32(2048), round4 = _mm_set1_epi32(8);
    const __m128i round16 = _mm_set1_epi32(1 << 15);
    const __m128i gains =
        _mm_setr_epi32(static_cast<int>(gains_q8[0]), static_cast<int>(gains_q8[1]),
                       static_cast<int>(gains_q8[2]), 0);
    for (std::size_t i = 0; i < pixels; ++i) {
        const std::size_t off = static_cast<std::size_t>(offset[i]);
        if (i + 1 == pixels || off + stride + 8 > src_size) {
            if (unit) {
                Remap<true>(src, stride, offset + i, weights + i * 4, 1, gains_q8, dst + i * 3);
            } else {
                Remap<false>(src, stride, offset + i, weights + i * 4, 1, gains_q8, dst + i * 3);
            }
            continue;
        }
        const std::uint8_t* p = src + off;
        __m128i w = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(weights + i * 4));
        __m128i top =
            _mm_shuffle_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p)), shuffle);
        __m128i bot = _mm_shuffle_epi8(
            _mm_loadl_epi64(reinterpret_cast<const __m128i*>(p + stride)), shuffle);
        __m128i v = _mm_add_epi32(_mm_madd_epi16(top, _mm_shuffle_epi32(w, 0x00)),
                                  _mm_madd_epi16(bot, _mm_shuffle_epi32(w, 0x55)));
        if (unit) {
            v = _mm_srli_epi32(_mm_add_epi32(v, round12), 12);
        } else {
            v = _mm_srli_epi32(_mm_add_epi32(v, round4), 4);
            v = _mm_srli_epi32(_mm_add_epi32(_mm_mullo_epi32(v, gains), round16), 16);
        }
        v = _mm_packus_epi16(_mm_packus_epi32(v, v), v);
        const int rgbx = _mm_cvtsi128_si32(v);
        std::memcpy(dst + i * 3, &rgbx, 4);
    }
}
#endif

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
// neighbours STEP bytes apart, for i in [begin, end).
template <int R, int STEP>
AIBO_CMOS_CLONES void BlurTaps(const std::uint8_t* __restrict src,
                               const std::uint16_t* __restrict w, int begin, int end,
                               std::uint8_t* __restrict dst) {
    for (int i = begin; i < end; ++i) {
        std::uint16_t acc = static_cast<std::uint16_t>(w[R] * src[i] + 128);
        for (int k = 1; k <= R; ++k) {
            acc = static_cast<std::uint16_t>(acc +
                                             w[R + k] * (src[i - k * STEP] + src[i + k * STEP]));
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

// v[i] += d[i], clamped to 0..255 (the chroma noise's offsets).
AIBO_CMOS_CLONES inline void AddOffsets(const std::int16_t* __restrict d, int count,
                                        std::uint8_t* __restrict v) {
    for (int i = 0; i < count; ++i) {
        int o = v[i] + d[i];
        v[i] = static_cast<std::uint8_t>(o < 0 ? 0 : (o > 255 ? 255 : o));
    }
}

}  // namespace camera::kernels
