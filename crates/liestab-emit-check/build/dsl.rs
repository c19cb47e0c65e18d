//! The DSL data files: a small parser of the attribute's arguments, independent of the
//! macro's.

use crate::expr::{bin, Ex, Names, FUNCTIONS};
use crate::rng::Rng;
use crate::system::{Col, Sys};

#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Tok {
    Ident(String),
    Num(String),
    Punct(char),
}

pub(crate) fn tokenize(text: &str) -> Vec<Tok> {
    let chars: Vec<char> = text.chars().collect();
    let mut toks = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c.is_whitespace() {
            i += 1;
        } else if c == '/' && chars.get(i + 1) == Some(&'/') {
            while i < chars.len() && chars[i] != '\n' {
                i += 1;
            }
        } else if c.is_ascii_alphabetic() || c == '_' {
            let start = i;
            while i < chars.len() && (chars[i].is_ascii_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            toks.push(Tok::Ident(chars[start..i].iter().collect()));
        } else if c.is_ascii_digit() {
            let start = i;
            while i < chars.len() && chars[i].is_ascii_digit() {
                i += 1;
            }
            if chars.get(i) == Some(&'.') && chars.get(i + 1).is_some_and(char::is_ascii_digit) {
                i += 1;
                while i < chars.len() && chars[i].is_ascii_digit() {
                    i += 1;
                }
            }
            if matches!(chars.get(i), Some('e' | 'E')) {
                i += 1;
                if matches!(chars.get(i), Some('+' | '-')) {
                    i += 1;
                }
                while i < chars.len() && chars[i].is_ascii_digit() {
                    i += 1;
                }
            }
            toks.push(Tok::Num(chars[start..i].iter().collect()));
        } else {
            toks.push(Tok::Punct(c));
            i += 1;
        }
    }
    toks
}

pub(crate) struct Parser {
    pub(crate) toks: Vec<Tok>,
    pub(crate) pos: usize,
}

pub(crate) enum Item {
    Field(String),
    Bracket(Box<Item>, Box<Item>),
}

impl Item {
    /// The field names of a left-normed bracket, innermost first: `[[a, b], c]` is `[a, b, c]`.
    fn left_normed(&self) -> Vec<&str> {
        match self {
            Item::Field(a) => vec![a],
            Item::Bracket(l, r) => match &**r {
                Item::Field(c) => {
                    let mut w = l.left_normed();
                    w.push(c);
                    w
                }
                Item::Bracket(..) => panic!("a column is a left-normed bracket"),
            },
        }
    }
}

impl Parser {
    pub(crate) fn peek(&self) -> Option<&Tok> {
        self.toks.get(self.pos)
    }

    pub(crate) fn bump(&mut self) -> Tok {
        let t = self.toks.get(self.pos).cloned().expect("unexpected end of the system");
        self.pos += 1;
        t
    }

    pub(crate) fn eat(&mut self, c: char) -> bool {
        if self.peek() == Some(&Tok::Punct(c)) {
            self.pos += 1;
            true
        } else {
            false
        }
    }

    pub(crate) fn expect(&mut self, c: char) {
        let t = self.bump();
        assert_eq!(t, Tok::Punct(c), "expected `{c}`");
    }

    pub(crate) fn ident(&mut self) -> String {
        match self.bump() {
            Tok::Ident(s) => s,
            t => panic!("expected a name, found {t:?}"),
        }
    }

    /// `open item, item, ... close` with an optional trailing comma.
    pub(crate) fn list<T>(
        &mut self,
        open: char,
        close: char,
        mut item: impl FnMut(&mut Self) -> T,
    ) -> Vec<T> {
        self.expect(open);
        let mut out = Vec::new();
        while !self.eat(close) {
            out.push(item(self));
            if !self.eat(',') {
                self.expect(close);
                break;
            }
        }
        out
    }

    pub(crate) fn expr(&mut self) -> Ex {
        let mut e = self.product();
        loop {
            if self.eat('+') {
                e = bin('+', e, self.product());
            } else if self.eat('-') {
                e = bin('-', e, self.product());
            } else {
                return e;
            }
        }
    }

    pub(crate) fn product(&mut self) -> Ex {
        let mut e = self.unary();
        loop {
            if self.eat('*') {
                e = bin('*', e, self.unary());
            } else if self.eat('/') {
                e = bin('/', e, self.unary());
            } else {
                return e;
            }
        }
    }

    pub(crate) fn unary(&mut self) -> Ex {
        if self.eat('-') {
            Ex::Neg(Box::new(self.unary()))
        } else {
            self.postfix()
        }
    }

    pub(crate) fn postfix(&mut self) -> Ex {
        let mut e = self.primary();
        while self.eat('.') {
            let f = function(&self.ident());
            let mut args = vec![e];
            args.extend(self.list('(', ')', Self::expr));
            e = Ex::Call(f, args, true);
        }
        e
    }

    pub(crate) fn primary(&mut self) -> Ex {
        match self.bump() {
            Tok::Num(s) => Ex::Num(s),
            Tok::Punct('(') => {
                let e = self.expr();
                self.expect(')');
                e
            }
            Tok::Ident(name) if self.peek() == Some(&Tok::Punct('(')) => {
                let f = function(&name);
                Ex::Call(f, self.list('(', ')', Self::expr), false)
            }
            Tok::Ident(name) => Ex::Name(name),
            t => panic!("unexpected {t:?} in an expression"),
        }
    }

    pub(crate) fn item(&mut self) -> Item {
        if self.peek() == Some(&Tok::Punct('[')) {
            let mut parts = self.list('[', ']', Self::item);
            assert_eq!(parts.len(), 2, "a bracket has two entries");
            let b = parts.pop().expect("two");
            let a = parts.pop().expect("two");
            Item::Bracket(Box::new(a), Box::new(b))
        } else {
            Item::Field(self.ident())
        }
    }
}

pub(crate) fn function(name: &str) -> &'static str {
    FUNCTIONS.iter().find(|f| **f == name).unwrap_or_else(|| panic!("unknown function {name}"))
}

/// The text between `#[liestab::system(` and its closing parenthesis.
pub(crate) fn attribute_arguments(text: &str) -> String {
    let open = "#[liestab::system(";
    let start = text.find(open).expect("a #[liestab::system] attribute") + open.len();
    let mut depth = 1;
    for (i, c) in text[start..].char_indices() {
        match c {
            '(' => depth += 1,
            ')' => {
                depth -= 1;
                if depth == 0 {
                    return text[start..start + i].to_string();
                }
            }
            _ => {}
        }
    }
    panic!("unbalanced #[liestab::system(...)]")
}

pub(crate) fn parse_system(name: &str, attr: &str, origin: &str, rng: &mut Rng) -> Sys {
    let mut p = Parser { toks: tokenize(attr), pos: 0 };
    let (mut state, mut raw_fields, mut items) = (Vec::new(), Vec::new(), Vec::new());
    while p.peek().is_some() {
        let key = p.ident();
        p.expect('=');
        match key.as_str() {
            "state" => state = p.list('[', ']', Parser::ident),
            "fields" => {
                raw_fields = p.list('{', '}', |p| {
                    let name = p.ident();
                    p.expect(':');
                    (name, p.list('[', ']', Parser::expr))
                })
            }
            "frame" => items = p.list('[', ']', Parser::item),
            other => panic!("unknown key {other}"),
        }
        if !p.eat(',') {
            assert!(p.peek().is_none(), "expected `,` after `{key} = ...`");
        }
    }
    let field_names: Vec<String> = raw_fields.iter().map(|(n, _)| n.clone()).collect();
    let mut params = Vec::new();
    let fields: Vec<Vec<Ex>> = raw_fields
        .into_iter()
        .map(|(_, es)| es.into_iter().map(|e| e.resolve(&state, &mut params)).collect())
        .collect();
    let index = |n: &str| field_names.iter().position(|f| f == n).expect("a field name");
    let frame = items
        .iter()
        .map(|it| {
            let letters: Vec<usize> = it.left_normed().iter().map(|n| index(n)).collect();
            Col::of(&letters).expect("a column of degree 1 to 4")
        })
        .collect();
    let param_values = params.iter().map(|_| rng.param_value()).collect();
    Sys {
        name: name.into(),
        doc: format!("The system of {origin}."),
        names: Names { state, params },
        param_values,
        fields,
        frame,
        attr: attr.to_string(),
        generic: false,
    }
}
