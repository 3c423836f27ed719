//! The weighting-function formulas of the ISCWSA JSON libraries, parsed once and evaluated
//! column by column (docs/model.md#position-uncertainty).
//!
//! The grammar is the one the published libraries are written in (spreadsheet formulas):
//! numbers, names, `+ - * / ^`, unary minus, parentheses, and calls `Name(a, b, ...)`.
//! `^` binds tighter than unary minus and is right-associative (`-x ^ 2` is `-(x²)`, as in
//! mathematics; no published formula puts a sign before a power's base). Function names
//! are matched without regard to case, as a spreadsheet does; variable names exactly.
//!
//! Hand-written rather than a parser crate: the grammar is eight rules, and the errors must
//! name the byte of the formula at fault, which a 150-line recursive descent does directly.

use std::fmt;

/// A parse failure: what, and the byte offset into the formula.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParseError {
    /// Byte offset into the formula.
    pub offset: usize,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "at byte {}: {}", self.offset, self.message)
    }
}

/// A function of one argument.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fun1 {
    /// Unary minus.
    Neg,
    /// Sine.
    Sin,
    /// Cosine.
    Cos,
    /// Tangent.
    Tan,
    /// Arcsine.
    Asin,
    /// Arccosine.
    Acos,
    /// Arctangent.
    Atan,
    /// Absolute value.
    Abs,
    /// Square root.
    Sqrt,
    /// e to the power.
    Exp,
    /// Natural logarithm.
    Ln,
    /// 1 up to 90°, −1 beyond: SPE 90408 Table 2's k for a tool whose canted accelerometers
    /// turn 180° above horizontal. Not a function of the grammar: built only for `IncCant`.
    TurnSign,
}

impl Fun1 {
    #[inline(always)]
    /// The function's value at `x`.
    pub fn apply(self, x: f64) -> f64 {
        match self {
            Fun1::Neg => -x,
            Fun1::Sin => x.sin(),
            Fun1::Cos => x.cos(),
            Fun1::Tan => x.tan(),
            Fun1::Asin => x.asin(),
            Fun1::Acos => x.acos(),
            Fun1::Atan => x.atan(),
            Fun1::Abs => x.abs(),
            Fun1::Sqrt => x.sqrt(),
            Fun1::Exp => x.exp(),
            Fun1::Ln => x.ln(),
            Fun1::TurnSign => {
                if x > std::f64::consts::FRAC_PI_2 {
                    -1.0
                } else {
                    1.0
                }
            }
        }
    }
}

/// A function of two arguments (the operators, and `Max`/`Min`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fun2 {
    /// a + b.
    Add,
    /// a − b.
    Sub,
    /// a × b.
    Mul,
    /// a ÷ b.
    Div,
    /// a to the power b.
    Pow,
    /// The larger of a and b.
    Max,
    /// The smaller of a and b.
    Min,
}

impl Fun2 {
    #[inline(always)]
    /// The function's value at `(a, b)`.
    pub fn apply(self, a: f64, b: f64) -> f64 {
        match self {
            Fun2::Add => a + b,
            Fun2::Sub => a - b,
            Fun2::Mul => a * b,
            Fun2::Div => a / b,
            Fun2::Pow => a.powf(b),
            // A spreadsheet's MAX/MIN: a NaN is not silently dropped.
            Fun2::Max => {
                if a.is_nan() || b.is_nan() {
                    f64::NAN
                } else {
                    a.max(b)
                }
            }
            Fun2::Min => {
                if a.is_nan() || b.is_nan() {
                    f64::NAN
                } else {
                    a.min(b)
                }
            }
        }
    }
}

/// The functions a formula may call, by name (any case), with their argument counts.
/// Anything else is refused by name: a model that needs it is not evaluated at all.
fn function(name: &str) -> Option<FunctionKind> {
    let f = match name.to_ascii_lowercase().as_str() {
        "sin" => FunctionKind::One(Fun1::Sin),
        "cos" => FunctionKind::One(Fun1::Cos),
        "tan" => FunctionKind::One(Fun1::Tan),
        "asin" => FunctionKind::One(Fun1::Asin),
        "acos" => FunctionKind::One(Fun1::Acos),
        "atan" => FunctionKind::One(Fun1::Atan),
        "abs" => FunctionKind::One(Fun1::Abs),
        "sqrt" => FunctionKind::One(Fun1::Sqrt),
        "exp" => FunctionKind::One(Fun1::Exp),
        "ln" => FunctionKind::One(Fun1::Ln),
        "max" => FunctionKind::Fold(Fun2::Max),
        "min" => FunctionKind::Fold(Fun2::Min),
        _ => return None,
    };
    Some(f)
}

#[derive(Debug, Clone, Copy)]
enum FunctionKind {
    One(Fun1),
    /// Two or more arguments, folded left to right.
    Fold(Fun2),
}

/// A parsed formula over named leaves. `L` is what a name resolved to.
#[derive(Debug, Clone, PartialEq)]
pub enum Expr<L> {
    /// A number.
    Num(f64),
    /// A name, resolved.
    Leaf(L),
    /// A function of one argument.
    Call1(Fun1, Box<Expr<L>>),
    /// A function of two arguments (the operators too).
    Call2(Fun2, Box<Expr<L>>, Box<Expr<L>>),
}

impl<L: Clone> Expr<L> {
    /// The same formula with every leaf mapped (a name bound to a value or a column).
    pub fn map_leaves<M>(&self, f: &mut impl FnMut(&L) -> Expr<M>) -> Expr<M> {
        match self {
            Expr::Num(x) => Expr::Num(*x),
            Expr::Leaf(l) => f(l),
            Expr::Call1(g, a) => Expr::Call1(*g, Box::new(a.map_leaves(f))),
            Expr::Call2(g, a, b) => {
                Expr::Call2(*g, Box::new(a.map_leaves(f)), Box::new(b.map_leaves(f)))
            }
        }
    }

    /// Whether some leaf is one `f` says yes to (no allocation: asked of every term at
    /// every walk).
    pub fn any_leaf(&self, f: &impl Fn(&L) -> bool) -> bool {
        match self {
            Expr::Num(_) => false,
            Expr::Leaf(l) => f(l),
            Expr::Call1(_, a) => a.any_leaf(f),
            Expr::Call2(_, a, b) => a.any_leaf(f) || b.any_leaf(f),
        }
    }

    /// Every leaf, in order.
    pub fn leaves(&self, out: &mut Vec<L>) {
        match self {
            Expr::Num(_) => {}
            Expr::Leaf(l) => out.push(l.clone()),
            Expr::Call1(_, a) => a.leaves(out),
            Expr::Call2(_, a, b) => {
                a.leaves(out);
                b.leaves(out);
            }
        }
    }

    /// Constants folded: a call whose arguments are all numbers becomes a number.
    pub fn folded(self) -> Self {
        match self {
            Expr::Call1(g, a) => match a.folded() {
                Expr::Num(x) => Expr::Num(g.apply(x)),
                a => Expr::Call1(g, Box::new(a)),
            },
            Expr::Call2(g, a, b) => match (a.folded(), b.folded()) {
                (Expr::Num(x), Expr::Num(y)) => Expr::Num(g.apply(x, y)),
                (a, b) => Expr::Call2(g, Box::new(a), Box::new(b)),
            },
            e => e,
        }
    }

    /// The formula is the number zero (most weights of most terms are).
    pub fn is_zero(&self) -> bool {
        matches!(self, Expr::Num(x) if *x == 0.0)
    }
}

/// Parses `text`, resolving each name with `resolve` (None = unknown, an error naming it).
pub fn parse<L>(
    text: &str,
    resolve: &mut impl FnMut(&str) -> Result<L, String>,
) -> Result<Expr<L>, ParseError> {
    let mut p = Parser {
        s: text.as_bytes(),
        i: 0,
        depth: 0,
    };
    let e = p.sum(resolve)?;
    p.skip_space();
    if p.i < p.s.len() {
        return Err(p.error(format!("unexpected '{}'", p.s[p.i] as char)));
    }
    Ok(e)
}

/// Nesting deeper than this is refused: no published formula comes near it, and a file
/// with thousands of parentheses must not overflow the stack.
const MAX_DEPTH: usize = 64;

struct Parser<'a> {
    s: &'a [u8],
    i: usize,
    depth: usize,
}

impl Parser<'_> {
    fn error(&self, message: String) -> ParseError {
        ParseError {
            offset: self.i,
            message,
        }
    }

    fn skip_space(&mut self) {
        while self.i < self.s.len() && self.s[self.i].is_ascii_whitespace() {
            self.i += 1;
        }
    }

    fn peek(&mut self) -> Option<u8> {
        self.skip_space();
        self.s.get(self.i).copied()
    }

    fn enter(&mut self) -> Result<(), ParseError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(self.error(format!("nested deeper than {MAX_DEPTH}")));
        }
        Ok(())
    }

    fn sum<L>(
        &mut self,
        r: &mut impl FnMut(&str) -> Result<L, String>,
    ) -> Result<Expr<L>, ParseError> {
        self.enter()?;
        let mut a = self.product(r)?;
        while let Some(c @ (b'+' | b'-')) = self.peek() {
            self.i += 1;
            let b = self.product(r)?;
            let f = if c == b'+' { Fun2::Add } else { Fun2::Sub };
            a = Expr::Call2(f, Box::new(a), Box::new(b));
        }
        self.depth -= 1;
        Ok(a)
    }

    fn product<L>(
        &mut self,
        r: &mut impl FnMut(&str) -> Result<L, String>,
    ) -> Result<Expr<L>, ParseError> {
        let mut a = self.unary(r)?;
        while let Some(c @ (b'*' | b'/')) = self.peek() {
            self.i += 1;
            let b = self.unary(r)?;
            let f = if c == b'*' { Fun2::Mul } else { Fun2::Div };
            a = Expr::Call2(f, Box::new(a), Box::new(b));
        }
        Ok(a)
    }

    fn unary<L>(
        &mut self,
        r: &mut impl FnMut(&str) -> Result<L, String>,
    ) -> Result<Expr<L>, ParseError> {
        match self.peek() {
            Some(b'-') => {
                self.i += 1;
                self.enter()?;
                let a = self.unary(r)?;
                self.depth -= 1;
                Ok(Expr::Call1(Fun1::Neg, Box::new(a)))
            }
            Some(b'+') => {
                self.i += 1;
                self.enter()?;
                let a = self.unary(r);
                self.depth -= 1;
                a
            }
            _ => self.power(r),
        }
    }

    fn power<L>(
        &mut self,
        r: &mut impl FnMut(&str) -> Result<L, String>,
    ) -> Result<Expr<L>, ParseError> {
        let base = self.atom(r)?;
        if self.peek() == Some(b'^') {
            self.i += 1;
            self.enter()?;
            // Right-associative, and the exponent may carry a sign: 2 ^ -1.
            let exponent = self.unary(r)?;
            self.depth -= 1;
            return Ok(Expr::Call2(Fun2::Pow, Box::new(base), Box::new(exponent)));
        }
        Ok(base)
    }

    fn atom<L>(
        &mut self,
        r: &mut impl FnMut(&str) -> Result<L, String>,
    ) -> Result<Expr<L>, ParseError> {
        match self.peek() {
            None => Err(self.error("formula ends where a value was expected".into())),
            Some(b'(') => {
                self.i += 1;
                let e = self.sum(r)?;
                if self.peek() != Some(b')') {
                    return Err(self.error("missing ')'".into()));
                }
                self.i += 1;
                Ok(e)
            }
            Some(c) if c.is_ascii_digit() || c == b'.' => self.number(),
            Some(c) if c.is_ascii_alphabetic() || c == b'_' => {
                let start = self.i;
                while self.i < self.s.len()
                    && (self.s[self.i].is_ascii_alphanumeric() || self.s[self.i] == b'_')
                {
                    self.i += 1;
                }
                // ok: the bytes are ASCII letters, digits and '_', checked above.
                let name = std::str::from_utf8(&self.s[start..self.i]).unwrap_or_default();
                if self.peek() == Some(b'(') {
                    self.i += 1;
                    self.call(name, start, r)
                } else {
                    r(name).map(Expr::Leaf).map_err(|message| ParseError {
                        offset: start,
                        message,
                    })
                }
            }
            Some(c) => Err(self.error(format!("unexpected '{}'", c as char))),
        }
    }

    fn call<L>(
        &mut self,
        name: &str,
        start: usize,
        r: &mut impl FnMut(&str) -> Result<L, String>,
    ) -> Result<Expr<L>, ParseError> {
        let kind = function(name).ok_or_else(|| ParseError {
            offset: start,
            message: format!("unsupported function '{name}'"),
        })?;
        let mut args = vec![self.sum(r)?];
        while self.peek() == Some(b',') {
            self.i += 1;
            args.push(self.sum(r)?);
        }
        if self.peek() != Some(b')') {
            return Err(self.error(format!("missing ')' after the arguments of {name}")));
        }
        self.i += 1;
        let got = args.len();
        let count_error = |want: &str| ParseError {
            offset: start,
            message: format!("{name} takes {want} argument(s), got {got}"),
        };
        match kind {
            FunctionKind::One(f) => {
                if args.len() != 1 {
                    return Err(count_error("1"));
                }
                let a = args.pop().ok_or_else(|| count_error("1"))?;
                Ok(Expr::Call1(f, Box::new(a)))
            }
            FunctionKind::Fold(f) => {
                if args.len() < 2 {
                    return Err(count_error("2 or more"));
                }
                let mut it = args.into_iter();
                let first = it.next().ok_or_else(|| count_error("2 or more"))?;
                Ok(it.fold(first, |a, b| Expr::Call2(f, Box::new(a), Box::new(b))))
            }
        }
    }

    fn number<L>(&mut self) -> Result<Expr<L>, ParseError> {
        let start = self.i;
        let s = self.s;
        let digits = |i: &mut usize| {
            while *i < s.len() && s[*i].is_ascii_digit() {
                *i += 1;
            }
        };
        digits(&mut self.i);
        if self.i < s.len() && s[self.i] == b'.' {
            self.i += 1;
            digits(&mut self.i);
        }
        if self.i < s.len() && (s[self.i] == b'e' || s[self.i] == b'E') {
            let mark = self.i;
            self.i += 1;
            if self.i < s.len() && (s[self.i] == b'+' || s[self.i] == b'-') {
                self.i += 1;
            }
            let before = self.i;
            digits(&mut self.i);
            if self.i == before {
                // Not an exponent after all ("2E" followed by a name is refused below).
                self.i = mark;
            }
        }
        let text = std::str::from_utf8(&s[start..self.i]).unwrap_or_default();
        text.parse::<f64>().map(Expr::Num).map_err(|_| ParseError {
            offset: start,
            message: format!("'{text}' is not a number"),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval(text: &str, x: f64) -> f64 {
        let e = parse(text, &mut |n| {
            if n == "x" {
                Ok(())
            } else {
                Err(format!("unknown variable '{n}'"))
            }
        })
        .unwrap(); // ok: test
        e.map_leaves(&mut |_| Expr::<()>::Num(x)).folded().num()
    }

    impl<L> Expr<L> {
        fn num(&self) -> f64 {
            match self {
                Expr::Num(x) => *x,
                _ => panic!("not folded"),
            }
        }
    }

    #[test]
    fn precedence_and_associativity() {
        assert_eq!(eval("1 + 2 * 3", 0.0), 7.0);
        assert_eq!(eval("2 ^ 3 ^ 2", 0.0), 512.0);
        assert_eq!(eval("-2 ^ 2", 0.0), -4.0);
        assert_eq!(eval("2 ^ -1", 0.0), 0.5);
        assert_eq!(eval("10 - 4 - 3", 0.0), 3.0);
        assert_eq!(eval("8 / 4 / 2", 0.0), 1.0);
        assert_eq!(eval("(1 + 2) * x", 2.0), 6.0);
        assert_eq!(eval("Max(1, Sqrt(10 / x))", 2.5), 2.0);
        assert_eq!(eval("max(1, 3, 2)", 0.0), 3.0);
        assert_eq!(eval("1.5e-1 * 2", 0.0), 0.3);
        assert_eq!(eval("Sin(x) ^ 0.25", 0.5), 0.5f64.sin().powf(0.25));
    }

    #[test]
    fn errors_name_the_place() {
        let mut r = |n: &str| -> Result<(), String> { Err(format!("unknown variable '{n}'")) };
        let e = parse("2 * TF", &mut r).unwrap_err();
        assert_eq!(e.offset, 4);
        let e = parse("Foo(1)", &mut r).unwrap_err();
        assert_eq!(e.message, "unsupported function 'Foo'");
        let e = parse("1 + ", &mut r).unwrap_err();
        assert_eq!(e.offset, 4);
        let e = parse("(1 + 2", &mut r).unwrap_err();
        assert!(e.message.contains("missing ')'"));
        let e = parse("Sin(1, 2)", &mut r).unwrap_err();
        assert!(e.message.contains("takes 1"));
        let e = parse("1 2", &mut r).unwrap_err();
        assert_eq!(e.offset, 2);
        let deep = "(".repeat(10_000) + "1" + &")".repeat(10_000);
        assert!(parse(&deep, &mut r).unwrap_err().message.contains("nested"));
    }
}
