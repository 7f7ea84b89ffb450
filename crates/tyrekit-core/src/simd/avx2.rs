//! [`Lanes`] in two AVX2 registers and [`Mask`] in two more (docs/simd.md#design): the interface of
//! `simd::avx512`, each operation one or two AVX/AVX2/FMA intrinsics per half, so that LLVM keeps the kernel's
//! values in registers on CPUs without AVX-512.
//!
//! Every operation executes AVX, AVX2 or FMA instructions: use this module only in code that runs after
//! `is_x86_feature_detected!` found AVX2 and FMA (the kernel's AVX2 entry point, docs/simd.md#dispatch, and tests
//! that check first). Inlined into a function compiled with those features, an operation is its instructions;
//! called from elsewhere it is a call of the intrinsic, correct but slow. Every operation rounds as its f64
//! counterpart does (`mul_add` as `f64::mul_add`); `frexp` and `scale`, one instruction each in AVX-512, are the
//! integer forms of `simd::portable`, so the bits are those of the other lanes.

use super::{MAGIC, W};
use std::arch::x86_64::{
    __m256d, _mm256_add_pd, _mm256_and_pd, _mm256_and_si256, _mm256_andnot_pd, _mm256_blendv_pd,
    _mm256_castpd_si256, _mm256_castsi256_pd, _mm256_cmp_pd, _mm256_cmpeq_epi64, _mm256_div_pd,
    _mm256_floor_pd, _mm256_fmadd_pd, _mm256_loadu_pd, _mm256_max_pd, _mm256_min_pd,
    _mm256_movemask_pd, _mm256_mul_pd, _mm256_or_pd, _mm256_or_si256, _mm256_set1_epi64x,
    _mm256_set1_pd, _mm256_setzero_si256, _mm256_slli_epi64, _mm256_sqrt_pd, _mm256_srli_epi64,
    _mm256_sub_pd, _mm256_xor_pd, _CMP_EQ_OQ, _CMP_GE_OQ, _CMP_GT_OQ, _CMP_LE_OQ, _CMP_LT_OQ,
    _CMP_NEQ_UQ, _CMP_UNORD_Q,
};
use std::ops::{Add, Div, Mul, Neg, Not, Sub};

lanes_of_the_equations!();

/// Whether the CPU runs this module's instructions (AVX2 and FMA; AVX2 implies AVX).
pub fn available() -> bool {
    is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma")
}

/// `$e`, an expression of AVX/AVX2/FMA intrinsics on values of this module.
macro_rules! avx2 {
    ($e:expr) => {
        // SAFETY: the module is used only where the CPU has AVX2 and FMA (the module docs); the intrinsics'
        // other requirements are met where they are called (in-bounds pointers in `load`).
        unsafe { $e }
    };
}

/// The intrinsic `$f` applied to the low halves of its operands (variables) and to their high halves, wrapped in
/// `$t`.
macro_rules! halves {
    ($t:ident, $f:ident $(::<$p:ident>)? ($($a:ident),*)) => {
        $t(avx2!($f $(::<$p>)? ($($a.0),*)), avx2!($f $(::<$p>)? ($($a.1),*)))
    };
}

/// [`W`] f64 values, one per operating point of a chunk: lanes 0-3 in one `ymm` register, 4-7 in another.
#[derive(Debug, Clone, Copy)]
pub struct Lanes(__m256d, __m256d);

/// One truth value per lane, from a comparison of [`Lanes`]: all bits of a lane set where it holds, as AVX's
/// comparisons give it.
#[derive(Debug, Clone, Copy)]
pub struct Mask(__m256d, __m256d);

/// A lane-wise comparison of `$a` and `$b` by the predicate `$p`.
macro_rules! compare {
    ($p:ident, $a:expr, $b:expr) => {{
        let (a, b): (Lanes, Lanes) = ($a, $b);
        halves!(Mask, _mm256_cmp_pd::<$p>(a, b))
    }};
}

/// 2^k as f64 for integer lanes -1022 <= k <= 1023: k + 1023 is in the low bits of k + 1023 + [`MAGIC`]
/// (the rest of whose bits, shifted out, are those of MAGIC), and the exponent field of 2^k.
#[inline(always)]
fn pow2(k: Lanes) -> Lanes {
    let biased = k + (MAGIC + 1023.0);
    Lanes(
        avx2!(_mm256_castsi256_pd(_mm256_slli_epi64::<52>(
            _mm256_castpd_si256(biased.0)
        ))),
        avx2!(_mm256_castsi256_pd(_mm256_slli_epi64::<52>(
            _mm256_castpd_si256(biased.1)
        ))),
    )
}

/// The integer lanes of the bit patterns of `x` combined with `bits` by the integer intrinsic `$f`.
macro_rules! with_bits {
    ($f:ident, $x:expr, $bits:expr) => {{
        let b = avx2!(_mm256_set1_epi64x($bits as i64));
        Lanes(
            avx2!(_mm256_castsi256_pd($f(_mm256_castpd_si256($x.0), b))),
            avx2!(_mm256_castsi256_pd($f(_mm256_castpd_si256($x.1), b))),
        )
    }};
}

impl Lanes {
    /// Every lane NaN.
    // SAFETY: an array of 4 f64 and an __m256d are 32 bytes each, and every bit pattern is valid for both.
    pub const NAN: Lanes = {
        let half = unsafe { std::mem::transmute::<[f64; 4], __m256d>([f64::NAN; 4]) };
        Lanes(half, half)
    };

    /// Every lane `x`.
    #[inline(always)]
    pub fn splat(x: f64) -> Lanes {
        let half = avx2!(_mm256_set1_pd(x));
        Lanes(half, half)
    }

    /// The lanes as an array.
    #[inline(always)]
    pub fn to_array(self) -> [f64; W] {
        // SAFETY: two __m256d are 64 bytes, as 8 f64, and every bit pattern is valid for both.
        unsafe { std::mem::transmute::<[__m256d; 2], [f64; W]>([self.0, self.1]) }
    }

    /// Lanes from an array.
    #[inline(always)]
    pub fn from_array(x: [f64; W]) -> Lanes {
        // SAFETY: as for `to_array`.
        let [low, high] = unsafe { std::mem::transmute::<[f64; W], [__m256d; 2]>(x) };
        Lanes(low, high)
    }

    /// Lanes from the first [`W`] values of `x`, or `x` padded with `pad` when it is shorter.
    #[inline(always)]
    pub fn load(x: &[f64], pad: f64) -> Lanes {
        match x.first_chunk::<W>() {
            // The two loads read x[0..4] and x[4..8], inside the slice.
            Some(full) => Lanes(
                avx2!(_mm256_loadu_pd(full.as_ptr())),
                avx2!(_mm256_loadu_pd(full[4..].as_ptr())),
            ),
            None => {
                let mut v = [pad; W];
                v[..x.len()].copy_from_slice(x);
                Lanes::from_array(v)
            }
        }
    }

    #[inline(always)]
    pub fn abs(self) -> Lanes {
        let bit = Lanes::splat(-0.0);
        halves!(Lanes, _mm256_andnot_pd(bit, self))
    }

    /// Lane-wise `self * b + c` with one rounding, `f64::mul_add`.
    #[inline(always)]
    pub fn mul_add(self, b: impl Into<Lanes>, c: impl Into<Lanes>) -> Lanes {
        let (b, c) = (b.into(), c.into());
        halves!(Lanes, _mm256_fmadd_pd(self, b, c))
    }

    /// Lane-wise `f64::copysign`: the magnitude of `self` with the sign of `sign`.
    #[inline(always)]
    pub fn copysign(self, sign: Lanes) -> Lanes {
        let bit = Lanes::splat(-0.0);
        let magnitude = halves!(Lanes, _mm256_andnot_pd(bit, self));
        let sign = halves!(Lanes, _mm256_and_pd(bit, sign));
        halves!(Lanes, _mm256_or_pd(magnitude, sign))
    }

    /// (m, e) with every positive finite lane = m 2^e, 1/2 <= m < 1, subnormal lanes too (scaled by 2^54 into
    /// the normal range first); unspecified elsewhere. The exponent field becomes an f64 as the low bits of
    /// 2^52 + field.
    #[inline(always)]
    pub fn frexp(self) -> (Lanes, Lanes) {
        let subnormal = self.lt(f64::MIN_POSITIVE);
        let scaled = subnormal.select(self * TWO_54, self);
        let m = with_bits!(_mm256_and_si256, scaled, 0x000f_ffff_ffff_ffff_u64);
        let m = with_bits!(_mm256_or_si256, m, 0x3fe0_0000_0000_0000_u64);
        let field = Lanes(
            avx2!(_mm256_castsi256_pd(_mm256_srli_epi64::<52>(
                _mm256_castpd_si256(scaled.0)
            ))),
            avx2!(_mm256_castsi256_pd(_mm256_srli_epi64::<52>(
                _mm256_castpd_si256(scaled.1)
            ))),
        );
        let field = with_bits!(_mm256_or_si256, field, TWO_52.to_bits()) - TWO_52;
        (m, field - subnormal.select(1022.0 + 54.0, 1022.0))
    }

    /// Lanes whose bit pattern has a bit of `bits` set.
    #[inline(always)]
    pub fn has_bits(self, bits: u64) -> Mask {
        let common = with_bits!(_mm256_and_si256, self, bits);
        let zero = avx2!(_mm256_setzero_si256());
        let none = Mask(
            avx2!(_mm256_castsi256_pd(_mm256_cmpeq_epi64(
                _mm256_castpd_si256(common.0),
                zero
            ))),
            avx2!(_mm256_castsi256_pd(_mm256_cmpeq_epi64(
                _mm256_castpd_si256(common.1),
                zero
            ))),
        );
        !none
    }

    /// Lane-wise `self * 2^n` for integer lanes `n` with |n| <= 2044, rounded once: the product with
    /// 2^floor(n/2), exact for the callers' `self` near 1, then with 2^(n - floor(n/2)), as `vscalefpd` does.
    #[inline(always)]
    pub fn scale(self, n: Lanes) -> Lanes {
        let half = n * 0.5;
        let half = halves!(Lanes, _mm256_floor_pd(half));
        self * pow2(half) * pow2(n - half)
    }

    #[inline(always)]
    pub fn sqrt(self) -> Lanes {
        halves!(Lanes, _mm256_sqrt_pd(self))
    }

    /// Lane-wise `f64::min` (a NaN lane gives the other operand, as `f64::min`).
    #[inline(always)]
    pub fn min(self, other: impl Into<Lanes>) -> Lanes {
        let o = other.into();
        // vminpd gives its second operand where either is NaN: o, so where o is NaN take self.
        let m = halves!(Lanes, _mm256_min_pd(self, o));
        compare!(_CMP_UNORD_Q, o, o).select(self, m)
    }

    /// Lane-wise `f64::max`.
    #[inline(always)]
    pub fn max(self, other: impl Into<Lanes>) -> Lanes {
        let o = other.into();
        let m = halves!(Lanes, _mm256_max_pd(self, o));
        compare!(_CMP_UNORD_Q, o, o).select(self, m)
    }

    /// Lane-wise `f64::clamp` to `[lo, hi]`; the callers' bounds are ordered model constants
    /// (docs/inputs-and-limits.md#parameters). A NaN lane stays NaN: vmaxpd and vminpd give their second operand,
    /// the lane, where either is NaN.
    #[inline(always)]
    pub fn clamp(self, lo: f64, hi: f64) -> Lanes {
        let (lo, hi) = (Lanes::splat(lo), Lanes::splat(hi));
        let above = halves!(Lanes, _mm256_max_pd(lo, self));
        halves!(Lanes, _mm256_min_pd(hi, above))
    }
}

register_lanes_common!();

impl Mask {
    /// The lanes' sign bits, lane i in bit i.
    #[inline(always)]
    fn bits(self) -> i32 {
        avx2!(_mm256_movemask_pd(self.0) | _mm256_movemask_pd(self.1) << 4)
    }

    /// The truth values as an array.
    #[inline(always)]
    pub fn to_array(self) -> [bool; W] {
        let bits = self.bits();
        let mut b = [false; W];
        for (i, x) in b.iter_mut().enumerate() {
            *x = bits >> i & 1 == 1;
        }
        b
    }

    /// Every lane `b`.
    #[inline(always)]
    pub fn splat(b: bool) -> Mask {
        let half = avx2!(_mm256_castsi256_pd(_mm256_set1_epi64x(if b {
            -1
        } else {
            0
        })));
        Mask(half, half)
    }

    /// Lane-wise `a` where the mask holds, `b` elsewhere.
    #[inline(always)]
    pub fn select(self, a: impl Into<Lanes>, b: impl Into<Lanes>) -> Lanes {
        let (a, b) = (a.into(), b.into());
        halves!(Lanes, _mm256_blendv_pd(b, a, self))
    }

    #[inline(always)]
    pub fn and(self, o: Mask) -> Mask {
        halves!(Mask, _mm256_and_pd(self, o))
    }

    #[inline(always)]
    pub fn or(self, o: Mask) -> Mask {
        halves!(Mask, _mm256_or_pd(self, o))
    }

    /// Whether the mask holds in any lane.
    #[inline(always)]
    pub fn any(self) -> bool {
        self.bits() != 0
    }

    /// Whether the mask holds in every lane.
    #[inline(always)]
    pub fn all(self) -> bool {
        self.bits() == 0xff
    }
}

macro_rules! binary_ops {
    ($($trait:ident $method:ident $intrinsic:ident;)*) => {$(
        impl $trait for Lanes {
            type Output = Lanes;
            #[inline(always)]
            fn $method(self, o: Lanes) -> Lanes {
                halves!(Lanes, $intrinsic(self, o))
            }
        }
    )*};
}

binary_ops! {
    Add add _mm256_add_pd;
    Sub sub _mm256_sub_pd;
    Mul mul _mm256_mul_pd;
    Div div _mm256_div_pd;
}

impl Neg for Lanes {
    type Output = Lanes;
    /// The sign bit flipped, as f64 negation (-0 for 0).
    #[inline(always)]
    fn neg(self) -> Lanes {
        let bit = Lanes::splat(-0.0);
        halves!(Lanes, _mm256_xor_pd(self, bit))
    }
}

impl Not for Mask {
    type Output = Mask;
    #[inline(always)]
    fn not(self) -> Mask {
        let ones = Mask::splat(true);
        halves!(Mask, _mm256_xor_pd(self, ones))
    }
}

/// 2^54, which scales a subnormal into the normal range.
const TWO_54: f64 = 18014398509481984.0;

/// 2^52: the f64 whose low mantissa bits read as an integer below 2^52.
const TWO_52: f64 = 4503599627370496.0;
