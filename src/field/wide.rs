//! Hot loops compiled for wider vector registers when the CPU has them.
//!
//! The crate is built for the baseline x86-64 (128-bit SSE2) so that one binary runs
//! everywhere; a kernel declared through [`wide_kernel!`] is compiled three times (baseline,
//! AVX2, AVX-512F) and the widest the CPU reports is called. Only the register width
//! changes: the same IEEE additions and multiplications on each element in the same order
//! (no FMA, which rounds differently), so results are bit-identical on every machine.
//! Written by hand: `multiversion` does this too, but a dozen lines do not warrant the
//! dependency and its proc-macro build.

/// Declares `fn name<T: Bound>(args) -> R` (at most one type parameter) whose body runs in
/// the widest vector instructions the CPU has.
macro_rules! wide_kernel {
    ($(#[$meta:meta])* $vis:vis fn $name:ident $(<$g:ident: $bound:path>)? ($($arg:ident: $ty:ty),* $(,)?) $body:block) => {
        $crate::field::wide::wide_kernel! {
            $(#[$meta])* $vis fn $name $(<$g: $bound>)? ($($arg: $ty),*) -> () $body
        }
    };
    ($(#[$meta:meta])* $vis:vis fn $name:ident $(<$g:ident: $bound:path>)? ($($arg:ident: $ty:ty),* $(,)?) -> $ret:ty $body:block) => {
        $(#[$meta])*
        $vis fn $name $(<$g: $bound>)? ($($arg: $ty),*) -> $ret {
            #[inline(always)]
            fn kernel $(<$g: $bound>)? ($($arg: $ty),*) -> $ret $body
            #[cfg(target_arch = "x86_64")]
            {
                #[target_feature(enable = "avx512f")]
                fn avx512 $(<$g: $bound>)? ($($arg: $ty),*) -> $ret {
                    kernel $(::<$g>)? ($($arg),*)
                }
                #[target_feature(enable = "avx2")]
                fn avx2 $(<$g: $bound>)? ($($arg: $ty),*) -> $ret {
                    kernel $(::<$g>)? ($($arg),*)
                }
                if std::arch::is_x86_feature_detected!("avx512f") {
                    // SAFETY: the CPU supports AVX-512F, checked just above.
                    return unsafe { avx512 $(::<$g>)? ($($arg),*) };
                }
                if std::arch::is_x86_feature_detected!("avx2") {
                    // SAFETY: the CPU supports AVX2, checked just above.
                    return unsafe { avx2 $(::<$g>)? ($($arg),*) };
                }
            }
            kernel $(::<$g>)? ($($arg),*)
        }
    };
}

pub(crate) use wide_kernel;

/// The cells k0..k1 of `x` and their west, east, south and north neighbours, as slices of
/// one length (so the loops over them need no bounds checks and vectorise).
#[inline(always)]
pub fn stencil_slices<T>(x: &[T], nx: usize, k0: usize, k1: usize) -> [&[T]; 5] {
    [
        &x[k0..k1],
        &x[k0 - 1..k1 - 1],
        &x[k0 + 1..k1 + 1],
        &x[k0 - nx..k1 - nx],
        &x[k0 + nx..k1 + nx],
    ]
}
