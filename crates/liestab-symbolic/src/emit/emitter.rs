//! The emitter: the Rust expression of every node of a schedule, the `let`s that bind them,
//! and the small token helpers that the other emitters share.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote, ToTokens};

use super::cse::{Schedule, Step};
use crate::expr::{Func, Graph, Id, Node, Real};

/// Emits the nodes of one schedule: temporaries for bound nodes, expressions for the rest.
pub(crate) struct Emitter<'a> {
    /// The graph the schedule is over.
    pub(crate) g: &'a Graph,
    /// The schedule: which nodes are bound, and in which order.
    pub(crate) s: &'a Schedule,
    /// Parameter names (the struct's fields), by index.
    pub(crate) params: &'a [String],
    /// The variable that stands for the time `t` (a potential's), if any.
    pub(crate) time: Option<u32>,
}

impl Emitter<'_> {
    /// The struct field behind parameter `k`.
    fn param(&self, k: u32) -> proc_macro2::Ident {
        format_ident!("{}", self.params[k as usize])
    }

    /// State variable `k` read from `x`, or the time `t`.
    fn var(&self, k: u32) -> TokenStream {
        if self.time == Some(k) {
            return quote!(t);
        }
        let k = lit(k as usize);
        quote!(x[#k])
    }

    /// The `let` statements of the schedule, in order.
    pub(crate) fn lets(&self) -> TokenStream {
        let mut out = TokenStream::new();
        for step in &self.s.steps {
            out.extend(match *step {
                Step::Var(k) => {
                    let v = format_ident!("__x{}", k);
                    let e = self.var(k);
                    quote!(let #v: T = #e;)
                }
                Step::Param(k) => {
                    let v = format_ident!("__p{}", k);
                    let field = self.param(k);
                    quote!(let #v: T = ::liestab::__private::c::<T>(self.#field);)
                }
                Step::Let(id) => {
                    let v = temp(id);
                    let e = self.node(id);
                    quote!(let #v: T = #e;)
                }
                Step::Recip(b, e) => {
                    let v = recip(b, e);
                    let one = constant(1.0);
                    let den = self.power(b, e);
                    quote!(let #v: T = #one / #den;)
                }
                Step::SinCos(s, c) => {
                    let (vs, vc) = (temp(s), temp(c));
                    let Node::Func(_, u) = *self.g.node(s) else { continue };
                    let u = self.expr(u);
                    quote!(let (#vs, #vc): (T, T) = ::liestab::__private::sin_cos::<T>(#u);)
                }
            });
        }
        out
    }

    /// `matrix[(i, j)] = entry;` for every non-zero output `(entry, i, j)`.
    pub(crate) fn fill(&self, matrix: &TokenStream, out: &[(Id, usize, usize)]) -> TokenStream {
        let mut ts = TokenStream::new();
        for &(id, i, j) in out {
            if self.g.is_zero(id) {
                continue;
            }
            let e = self.expr(id);
            let (i, j) = (lit(i), lit(j));
            ts.extend(quote!(#matrix[(#i, #j)] = #e;));
        }
        ts
    }

    /// The expression for `id`: its temporary if bound, else its node inline.
    pub(crate) fn expr(&self, id: Id) -> TokenStream {
        if self.s.bound[id.index()] {
            match self.g.node(id) {
                Node::Var(k) => {
                    let v = format_ident!("__x{}", *k);
                    quote!(#v)
                }
                Node::Param(k) => {
                    let v = format_ident!("__p{}", *k);
                    quote!(#v)
                }
                _ => {
                    let v = temp(id);
                    quote!(#v)
                }
            }
        } else {
            self.node(id)
        }
    }

    /// The node `id` itself, its operands by [`expr`](Self::expr).
    fn node(&self, id: Id) -> TokenStream {
        match self.g.node(id) {
            Node::Const(c) => constant(c.get()),
            Node::Pi => quote!(<T as ::liestab::__private::RealField>::pi()),
            Node::Var(k) => self.var(*k),
            Node::Param(k) => {
                let field = self.param(*k);
                quote!(::liestab::__private::c::<T>(self.#field))
            }
            Node::Sum(k, ts) => self.sum(k.get(), ts),
            Node::Product(fs) => self.product(fs),
            Node::Powf(b, e) => {
                let (b, e) = (self.expr(*b), self.expr(*e));
                quote!(<T as ::liestab::__private::ComplexField>::powf(#b, #e))
            }
            Node::Func(f, a) => {
                let a = self.expr(*a);
                // The DSL names are those of nalgebra's `ComplexField` methods; the runtime's
                // own `sin`, `cos` and `sqrt` take `f32`'s kernels in `f32` (no soft `f64` on a
                // single-precision FPU), the libm crate's sine and cosine in `f64` and
                // `ComplexField`'s for other types.
                let name = format_ident!("{}", f.name());
                match f {
                    Func::Sin | Func::Cos | Func::Sqrt => {
                        quote!(::liestab::__private::#name::<T>(#a))
                    }
                    _ => quote!(<T as ::liestab::__private::ComplexField>::#name(#a)),
                }
            }
            Node::Atan2(y, x) => {
                let (y, x) = (self.expr(*y), self.expr(*x));
                quote!(<T as ::liestab::__private::RealField>::atan2(#y, #x))
            }
        }
    }

    /// `(k + c0 t0 + c1 t1 ...)`, unit coefficients dropped and signs outside the magnitudes.
    fn sum(&self, k: f64, ts: &[(Id, Real)]) -> TokenStream {
        let mut out = TokenStream::new();
        let mut first = true;
        if k != 0.0 {
            out.extend(constant(k));
            first = false;
        }
        for &(t, c) in ts {
            let c = c.get();
            let e = self.expr(t);
            let mag = c.abs();
            let term = if mag == 1.0 {
                e
            } else {
                let k = constant(mag);
                quote!(#k * #e)
            };
            out.extend(match (first, c < 0.0) {
                (true, false) => term,
                (true, true) => quote!(-#term),
                (false, false) => quote!(+ #term),
                (false, true) => quote!(- #term),
            });
            first = false;
        }
        quote!((#out))
    }

    /// `(num / (den))` of the factors `base^e`: positive powers and the shared reciprocals
    /// multiplied in the numerator, the other negative powers in the denominator.
    fn product(&self, fs: &[(Id, i32)]) -> TokenStream {
        let shared = |b: Id, e: i32| e < 0 && self.s.recips.contains(&(b, -e));
        let mut num: Vec<TokenStream> =
            fs.iter().filter(|f| f.1 > 0).map(|&(b, e)| self.power(b, e)).collect();
        for &(b, e) in fs.iter().filter(|f| shared(f.0, f.1)) {
            let v = recip(b, -e);
            num.push(quote!(#v));
        }
        let den: Vec<TokenStream> = fs
            .iter()
            .filter(|f| f.1 < 0 && !shared(f.0, f.1))
            .map(|&(b, e)| self.power(b, -e))
            .collect();
        let num = if num.is_empty() { constant(1.0) } else { join_mul(num) };
        if den.is_empty() {
            quote!((#num))
        } else {
            let den = join_mul(den);
            quote!((#num / (#den)))
        }
    }

    /// `base^e` for `e > 0`: the base itself for `e = 1`, else `powi`.
    fn power(&self, base: Id, e: i32) -> TokenStream {
        let be = self.expr(base);
        if e == 1 {
            be
        } else {
            let e = Literal::i32_unsuffixed(e);
            quote!(::liestab::__private::powi::<T>(#be, #e))
        }
    }
}

/// `::liestab::nalgebra`, where the emitted code's vector and matrix types live (`#NA` in
/// `quote!`).
pub(crate) const NA: Nalgebra = Nalgebra;

/// The path behind [`NA`].
pub(crate) struct Nalgebra;

impl ToTokens for Nalgebra {
    fn to_tokens(&self, tokens: &mut TokenStream) {
        tokens.extend(quote!(::liestab::nalgebra));
    }
}

/// The attributes of every emitted function: `#[inline]` (or the `inline(...)` given) and the
/// lints that generated straight-line code trips (unused bindings, redundant parentheses).
pub(crate) fn fn_attributes(inline: TokenStream) -> TokenStream {
    quote! {
        #[#inline]
        #[allow(unused_variables, unused_parens, clippy::all, clippy::pedantic)]
    }
}

/// An unsuffixed integer literal.
pub(crate) fn lit(v: usize) -> Literal {
    Literal::usize_unsuffixed(v)
}

/// `a * b * c`.
fn join_mul(parts: Vec<TokenStream>) -> TokenStream {
    let mut out = TokenStream::new();
    for (i, p) in parts.into_iter().enumerate() {
        if i > 0 {
            out.extend(quote!(*));
        }
        out.extend(p);
    }
    out
}

/// The temporary holding `1 / base^e`.
fn recip(base: Id, e: i32) -> proc_macro2::Ident {
    format_ident!("__r{}_{}", base.index(), e.unsigned_abs() as usize)
}

fn temp(id: Id) -> proc_macro2::Ident {
    format_ident!("__t{}", id.index())
}

/// `c::<T>(v)` with `v` as an `f64` literal; negative values are negated outside. A value that
/// is not finite cannot reach here ([`emit_impl`](super::emit_impl) and the solve's plan refuse
/// them); it would be emitted as NaN rather than panic.
pub(crate) fn constant(v: f64) -> TokenStream {
    let v = if v.is_finite() { v } else { f64::NAN };
    if v.is_nan() {
        return quote!(::liestab::__private::c::<T>(::core::f64::NAN));
    }
    let lit = Literal::f64_suffixed(v.abs());
    if v < 0.0 {
        quote!((-::liestab::__private::c::<T>(#lit)))
    } else {
        quote!(::liestab::__private::c::<T>(#lit))
    }
}

/// `coef * v`, dropping a unit coefficient; `None` for a zero coefficient.
pub(crate) fn times(em: &Emitter<'_>, coef: Id, v: TokenStream) -> Option<TokenStream> {
    match em.g.as_const(coef) {
        Some(0.0) => None,
        Some(1.0) => Some(v),
        Some(-1.0) => Some(quote!((-#v))),
        _ => {
            let c = em.expr(coef);
            Some(quote!((#c * #v)))
        }
    }
}

/// `(t0 + t1 + ...)`, or zero for no terms.
pub(crate) fn sum(terms: Vec<TokenStream>) -> TokenStream {
    if terms.is_empty() {
        return constant(0.0);
    }
    let mut it = terms.into_iter();
    let first = it.next().unwrap_or_default();
    quote!((#first #(+ #it)*))
}
