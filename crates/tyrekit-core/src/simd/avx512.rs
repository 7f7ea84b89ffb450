//! [`Lanes`] in one AVX-512 register and [`Mask`] in one mask register (docs/simd.md#design): the interface of
//! `simd::portable`, each operation one or two AVX-512F/DQ intrinsics, so that LLVM keeps the kernel's values
//! in registers from one equation to the next instead of moving arrays through the stack.
//!
//! Every operation executes AVX-512F or AVX-512DQ instructions: use this module only in code that runs after
//! `is_x86_feature_detected!` found both (the kernel's AVX-512 entry point, docs/simd.md#dispatch, and tests
//! that check first). Inlined into a function compiled with those features, an operation is its instructions;
//! called from elsewhere it is a call of the intrinsic, correct but slow. Every operation rounds as its f64
//! counterpart does (`mul_add` as `f64::mul_add`), so the bits are those of the portable lanes.

use super::W;
use std::arch::x86_64::{
    __m512d, __mmask8, _mm512_abs_pd, _mm512_add_pd, _mm512_and_pd, _mm512_andnot_pd,
    _mm512_castpd_si512, _mm512_cmp_pd_mask, _mm512_div_pd, _mm512_fmadd_pd, _mm512_getexp_pd,
    _mm512_getmant_pd, _mm512_loadu_pd, _mm512_mask_blend_pd, _mm512_mask_loadu_pd, _mm512_max_pd,
    _mm512_min_pd, _mm512_mul_pd, _mm512_or_pd, _mm512_scalef_pd, _mm512_set1_epi64,
    _mm512_set1_pd, _mm512_sqrt_pd, _mm512_sub_pd, _mm512_test_epi64_mask, _mm512_xor_pd,
    _CMP_EQ_OQ, _CMP_GE_OQ, _CMP_GT_OQ, _CMP_LE_OQ, _CMP_LT_OQ, _CMP_NEQ_UQ, _CMP_UNORD_Q,
    _MM_MANT_NORM_P5_1, _MM_MANT_SIGN_ZERO,
};
use std::ops::{Add, Div, Mul, Neg, Not, Sub};

lanes_of_the_equations!();

/// Whether the CPU runs this module's instructions (AVX-512F and AVX-512DQ).
pub fn available() -> bool {
    is_x86_feature_detected!("avx512f") && is_x86_feature_detected!("avx512dq")
}

/// `$e`, an expression of AVX-512F/DQ intrinsics on values of this module.
macro_rules! avx512 {
    ($e:expr) => {
        // SAFETY: the module is used only where the CPU has AVX-512F and AVX-512DQ (the module docs); the
        // intrinsics' other requirements are met where they are called (in-bounds pointers in `load`).
        unsafe { $e }
    };
}

/// [`W`] f64 values, one per operating point of a chunk, in one `zmm` register.
#[derive(Debug, Clone, Copy)]
pub struct Lanes(__m512d);

/// One truth value per lane, from a comparison of [`Lanes`], in one `k` register.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Mask(__mmask8);

/// A lane-wise comparison of `$a` and `$b` by the predicate `$p`.
macro_rules! compare {
    ($p:ident, $a:expr, $b:expr) => {{
        let (a, b): (Lanes, Lanes) = ($a, $b);
        Mask(avx512!(_mm512_cmp_pd_mask::<$p>(a.0, b.0)))
    }};
}

impl Lanes {
    /// Every lane NaN.
    // SAFETY: an array of 8 f64 and an __m512d are 64 bytes each, and every bit pattern is valid for both.
    pub const NAN: Lanes =
        Lanes(unsafe { std::mem::transmute::<[f64; W], __m512d>([f64::NAN; W]) });

    /// Every lane `x`.
    #[inline(always)]
    pub fn splat(x: f64) -> Lanes {
        Lanes(avx512!(_mm512_set1_pd(x)))
    }

    /// The lanes as an array.
    #[inline(always)]
    pub fn to_array(self) -> [f64; W] {
        // SAFETY: as for `NAN`.
        unsafe { std::mem::transmute::<__m512d, [f64; W]>(self.0) }
    }

    /// Lanes from an array.
    #[inline(always)]
    pub fn from_array(x: [f64; W]) -> Lanes {
        // SAFETY: as for `NAN`.
        Lanes(unsafe { std::mem::transmute::<[f64; W], __m512d>(x) })
    }

    /// Lanes from the first [`W`] values of `x`, or `x` padded with `pad` when it is shorter.
    #[inline(always)]
    pub fn load(x: &[f64], pad: f64) -> Lanes {
        if x.len() >= W {
            Lanes(avx512!(_mm512_loadu_pd(x.as_ptr())))
        } else {
            // The mask selects the first x.len() < 8 values: the load touches no memory beyond the slice.
            let lanes = (1u8 << x.len()) - 1;
            Lanes(avx512!(_mm512_mask_loadu_pd(
                _mm512_set1_pd(pad),
                lanes,
                x.as_ptr()
            )))
        }
    }

    #[inline(always)]
    pub fn abs(self) -> Lanes {
        Lanes(avx512!(_mm512_abs_pd(self.0)))
    }

    /// Lane-wise `self * b + c` with one rounding, `f64::mul_add`.
    #[inline(always)]
    pub fn mul_add(self, b: impl Into<Lanes>, c: impl Into<Lanes>) -> Lanes {
        Lanes(avx512!(_mm512_fmadd_pd(self.0, b.into().0, c.into().0)))
    }

    /// Lane-wise `f64::copysign`: the magnitude of `self` with the sign of `sign`.
    #[inline(always)]
    pub fn copysign(self, sign: Lanes) -> Lanes {
        let bit = avx512!(_mm512_set1_pd(-0.0));
        Lanes(avx512!(_mm512_or_pd(
            _mm512_andnot_pd(bit, self.0),
            _mm512_and_pd(bit, sign.0)
        )))
    }

    /// (m, e) with every positive finite lane = m 2^e, 1/2 <= m < 1, subnormal lanes too (`vgetmantpd`,
    /// `vgetexppd`); unspecified elsewhere.
    #[inline(always)]
    pub fn frexp(self) -> (Lanes, Lanes) {
        let m = avx512!(_mm512_getmant_pd::<_MM_MANT_NORM_P5_1, _MM_MANT_SIGN_ZERO>(
            self.0
        ));
        let e = avx512!(_mm512_getexp_pd(self.0));
        (Lanes(m), Lanes(e) + 1.0)
    }

    /// Lanes whose bit pattern has a bit of `bits` set.
    #[inline(always)]
    pub fn has_bits(self, bits: u64) -> Mask {
        Mask(avx512!(_mm512_test_epi64_mask(
            _mm512_castpd_si512(self.0),
            _mm512_set1_epi64(bits as i64)
        )))
    }

    /// Lane-wise `self * 2^n` for integer lanes `n`, rounded once (`vscalefpd`).
    #[inline(always)]
    pub fn scale(self, n: Lanes) -> Lanes {
        Lanes(avx512!(_mm512_scalef_pd(self.0, n.0)))
    }

    #[inline(always)]
    pub fn sqrt(self) -> Lanes {
        Lanes(avx512!(_mm512_sqrt_pd(self.0)))
    }

    /// Lane-wise `f64::min` (a NaN lane gives the other operand, as `f64::min`).
    #[inline(always)]
    pub fn min(self, other: impl Into<Lanes>) -> Lanes {
        let o = other.into();
        // vminpd gives its second operand where either is NaN: o, so where o is NaN take self.
        let m = Lanes(avx512!(_mm512_min_pd(self.0, o.0)));
        compare!(_CMP_UNORD_Q, o, o).select(self, m)
    }

    /// Lane-wise `f64::max`.
    #[inline(always)]
    pub fn max(self, other: impl Into<Lanes>) -> Lanes {
        let o = other.into();
        let m = Lanes(avx512!(_mm512_max_pd(self.0, o.0)));
        compare!(_CMP_UNORD_Q, o, o).select(self, m)
    }

    /// Lane-wise `f64::clamp` to `[lo, hi]`; the callers' bounds are ordered model constants
    /// (docs/inputs-and-limits.md#parameters). A NaN lane stays NaN: vmaxpd and vminpd give their second operand,
    /// the lane, where either is NaN.
    #[inline(always)]
    pub fn clamp(self, lo: f64, hi: f64) -> Lanes {
        Lanes(avx512!(_mm512_min_pd(
            _mm512_set1_pd(hi),
            _mm512_max_pd(_mm512_set1_pd(lo), self.0)
        )))
    }
}

register_lanes_common!();

impl Mask {
    /// The truth values as an array.
    #[inline(always)]
    pub fn to_array(self) -> [bool; W] {
        let mut b = [false; W];
        for (i, x) in b.iter_mut().enumerate() {
            *x = self.0 >> i & 1 == 1;
        }
        b
    }

    /// Every lane `b`.
    #[inline(always)]
    pub fn splat(b: bool) -> Mask {
        Mask(if b { 0xff } else { 0 })
    }

    /// Lane-wise `a` where the mask holds, `b` elsewhere.
    #[inline(always)]
    pub fn select(self, a: impl Into<Lanes>, b: impl Into<Lanes>) -> Lanes {
        Lanes(avx512!(_mm512_mask_blend_pd(
            self.0,
            b.into().0,
            a.into().0
        )))
    }

    #[inline(always)]
    pub fn and(self, o: Mask) -> Mask {
        Mask(self.0 & o.0)
    }

    #[inline(always)]
    pub fn or(self, o: Mask) -> Mask {
        Mask(self.0 | o.0)
    }

    /// Whether the mask holds in any lane.
    #[inline(always)]
    pub fn any(self) -> bool {
        self.0 != 0
    }

    /// Whether the mask holds in every lane.
    #[inline(always)]
    pub fn all(self) -> bool {
        self.0 == 0xff
    }
}

macro_rules! binary_ops {
    ($($trait:ident $method:ident $intrinsic:ident;)*) => {$(
        impl $trait for Lanes {
            type Output = Lanes;
            #[inline(always)]
            fn $method(self, o: Lanes) -> Lanes {
                Lanes(avx512!($intrinsic(self.0, o.0)))
            }
        }
    )*};
}

binary_ops! {
    Add add _mm512_add_pd;
    Sub sub _mm512_sub_pd;
    Mul mul _mm512_mul_pd;
    Div div _mm512_div_pd;
}

impl Neg for Lanes {
    type Output = Lanes;
    /// The sign bit flipped, as f64 negation (-0 for 0).
    #[inline(always)]
    fn neg(self) -> Lanes {
        Lanes(avx512!(_mm512_xor_pd(self.0, _mm512_set1_pd(-0.0))))
    }
}

impl Not for Mask {
    type Output = Mask;
    #[inline(always)]
    fn not(self) -> Mask {
        Mask(!self.0)
    }
}
