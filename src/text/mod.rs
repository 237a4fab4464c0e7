//! Every string a person sees, in Japanese and English: the one string table.
//!
//! A string is a [`Tr`], an English and a Japanese text side by side; [`Tr::get`] gives the one
//! in the current language ([`lang`]). Strings live in tables declared with [`table!`], one per
//! area (the shell, each demo, the shared widgets), next to the code that shows them: the macro
//! will not compile an entry without both languages. This module is only the machinery and
//! knows no table; `crate::catalogue` lists every table (each demo's through its registry
//! entry), so that the tests can check every string (a glyph for every character in the
//! bundled fonts, the same `{name}` placeholders in both languages).
//!
//! Why a typed table and not a localisation crate (fluent, rust-i18n): egui redraws every
//! frame, so a lookup must be a field read, not a parse or a hash lookup by string key, and a
//! missing translation must be a compile error, not a fallback at run time. Kebab-case ids of
//! readouts and demos stay English and are never translated (tests and scripts read them).
//!
//! The language is per thread ([`set_lang`]): the viewer sets it at the start of every frame
//! from its own state, so parallel tests in one process can each draw in their own language.

pub mod breaks;
pub mod glossary;

use std::cell::Cell;
use std::fmt::Display;

/// A language kaiten speaks.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Lang {
    /// English.
    #[default]
    En,
    /// 日本語.
    Ja,
}

impl Lang {
    /// Both, in the order the language key cycles through them.
    pub const ALL: [Lang; 2] = [Lang::En, Lang::Ja];

    /// `en` or `ja` (`--lang`, the settings file).
    pub fn code(self) -> &'static str {
        match self {
            Lang::En => "en",
            Lang::Ja => "ja",
        }
    }

    /// The language's name in itself ("English", "日本語").
    pub fn name(self) -> &'static str {
        match self {
            Lang::En => "English",
            Lang::Ja => "日本語",
        }
    }

    /// `en` / `ja` (any case); anything else is an error naming both.
    pub fn parse(s: &str) -> Result<Lang, String> {
        match s.trim().to_ascii_lowercase().as_str() {
            "en" => Ok(Lang::En),
            "ja" => Ok(Lang::Ja),
            _ => Err(format!("unknown language {s:?}: expected ja or en")),
        }
    }

    /// The other language (the language key).
    pub fn next(self) -> Lang {
        match self {
            Lang::En => Lang::Ja,
            Lang::Ja => Lang::En,
        }
    }

    /// The language of a POSIX locale, as the C library reads it: the first of `LC_ALL`,
    /// `LC_MESSAGES`, `LANG` that is set and not empty decides; `ja…` is Japanese, anything
    /// else (including `C` and nothing set) English.
    pub fn from_locale(var: impl Fn(&str) -> Option<String>) -> Lang {
        let locale = ["LC_ALL", "LC_MESSAGES", "LANG"]
            .iter()
            .find_map(|v| var(v).filter(|s| !s.is_empty()));
        match locale {
            Some(l) if l.to_ascii_lowercase().starts_with("ja") => Lang::Ja,
            _ => Lang::En,
        }
    }

    /// [`Lang::from_locale`] of this process's environment.
    pub fn from_env() -> Lang {
        Lang::from_locale(|v| std::env::var(v).ok())
    }
}

thread_local! {
    static LANG: Cell<Lang> = const { Cell::new(Lang::En) };
}

/// This thread's language (English until [`set_lang`]).
pub fn lang() -> Lang {
    LANG.with(Cell::get)
}

/// Sets this thread's language.
pub fn set_lang(lang: Lang) {
    LANG.with(|l| l.set(lang));
}

/// One string in both languages. Build it in a [`table!`]; show it with [`Tr::get`], or
/// [`Tr::fill`] when it has `{name}` placeholders.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Tr {
    /// English.
    pub en: &'static str,
    /// Japanese.
    pub ja: &'static str,
}

impl Tr {
    /// The pair.
    pub const fn new(en: &'static str, ja: &'static str) -> Self {
        Self { en, ja }
    }

    /// The text in `lang`.
    pub fn of(self, lang: Lang) -> &'static str {
        match lang {
            Lang::En => self.en,
            Lang::Ja => self.ja,
        }
    }

    /// The text in the current language ([`lang`]).
    pub fn get(self) -> &'static str {
        self.of(lang())
    }

    /// The text in the current language with each `{name}` replaced by its value in `args`
    /// (a name not in `args` stays as it is; the tests check that both languages use the
    /// same names).
    pub fn fill(self, args: &[(&str, &dyn Display)]) -> String {
        let mut out = self.get().to_string();
        for (name, value) in args {
            out = out.replace(&format!("{{{name}}}"), &value.to_string());
        }
        out
    }

    /// A [`Message`] of this text, to be given its values with [`Message::with`].
    pub fn msg(self) -> Message {
        Message {
            text: self,
            args: Vec::new(),
        }
    }

    /// The `{name}` placeholders of `text`, sorted.
    pub fn placeholders(text: &str) -> Vec<&str> {
        let mut names: Vec<&str> = text
            .split('{')
            .skip(1)
            .filter_map(|rest| rest.split_once('}').map(|(name, _)| name))
            .filter(|name| {
                !name.is_empty() && name.chars().all(|c| c.is_alphanumeric() || c == '_')
            })
            .collect();
        names.sort_unstable();
        names
    }
}

/// A text of the table with the values of its `{name}` placeholders, kept apart until it is
/// shown, so that one value can be shown in either language: what library errors carry (the
/// window shows them in its language; their `Display`, which the CLI prints, is English). A
/// value is verbatim (a number, a file or joint name, a token of the file) or itself a message
/// (a phrase of the table).
#[derive(Clone, Debug, PartialEq)]
pub struct Message {
    text: Tr,
    args: Vec<(&'static str, Arg)>,
}

/// A placeholder's value in a [`Message`].
#[derive(Clone, Debug, PartialEq)]
enum Arg {
    Verbatim(String),
    Phrase(Message),
    List(Vec<Message>),
}

impl Message {
    /// `{name}` shows `value` as it is, in both languages.
    pub fn with(mut self, name: &'static str, value: impl Display) -> Self {
        self.args.push((name, Arg::Verbatim(value.to_string())));
        self
    }

    /// `{name}` shows `phrase` in the message's language.
    pub fn with_msg(mut self, name: &'static str, phrase: Message) -> Self {
        self.args.push((name, Arg::Phrase(phrase)));
        self
    }

    /// A message that says nothing: the value of a placeholder with nothing to add.
    pub fn empty() -> Self {
        Tr::new("", "").msg()
    }

    /// `{name}` shows `phrases` in the message's language, one after another, separated as
    /// the language separates a list ("a, b" in English, "a、b" in Japanese).
    pub fn with_list(mut self, name: &'static str, phrases: Vec<Message>) -> Self {
        self.args.push((name, Arg::List(phrases)));
        self
    }

    /// The message in `lang`.
    pub fn of(&self, lang: Lang) -> String {
        let mut out = self.text.of(lang).to_string();
        for (name, value) in &self.args {
            let value = match value {
                Arg::Verbatim(s) => s.clone(),
                Arg::Phrase(m) => m.of(lang),
                Arg::List(items) => {
                    let parts: Vec<String> = items.iter().map(|m| m.of(lang)).collect();
                    parts.join(match lang {
                        Lang::En => ", ",
                        Lang::Ja => "、",
                    })
                }
            };
            out = out.replace(&format!("{{{name}}}"), &value);
        }
        out
    }

    /// The message in the current language ([`lang`]).
    pub fn get(&self) -> String {
        self.of(lang())
    }
}

impl From<Tr> for Message {
    fn from(text: Tr) -> Self {
        text.msg()
    }
}

/// English: what the CLI prints.
impl Display for Message {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.of(Lang::En))
    }
}

impl std::error::Error for Message {}

/// `Display` (English: what the CLI prints) and `Error` for an error type whose
/// `fn message(&self) -> Message` says it in either language (what the window shows): the
/// table is the one source of both.
#[macro_export]
macro_rules! text_error {
    ($ty:ty) => {
        impl std::fmt::Display for $ty {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(&self.message().of($crate::text::Lang::En))
            }
        }

        impl std::error::Error for $ty {}
    };
}
pub use text_error as error;

/// Declares a string table: a struct with one [`Tr`] field per entry, a const holding it, and
/// `entries()` listing them by name (what `crate::catalogue` collects for the tests).
///
/// ```text
/// crate::text::table! {
///     /// The quiz's strings.
///     pub(crate) TEXT: Strings {
///         heading: "What rotation is this?", "これはどんな回転？";
///     }
/// }
/// ```
#[macro_export]
macro_rules! text_table {
    (
        $(#[$meta:meta])*
        $vis:vis $name:ident : $ty:ident {
            $( $(#[$fmeta:meta])* $field:ident : $en:expr , $ja:expr ; )*
        }
    ) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug)]
        $vis struct $ty {
            $( $(#[$fmeta])* pub $field: $crate::text::Tr, )*
        }

        $(#[$meta])*
        $vis const $name: $ty = $ty {
            $( $field: $crate::text::Tr::new($en, $ja), )*
        };

        impl $ty {
            /// Every entry, by field name.
            #[allow(dead_code)]
            pub fn entries(&self) -> Vec<(&'static str, $crate::text::Tr)> {
                vec![$( (stringify!($field), self.$field), )*]
            }
        }
    };
}
pub use text_table as table;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_locale_decides_in_posix_order() {
        let env = |pairs: &'static [(&'static str, &'static str)]| {
            move |v: &str| {
                pairs
                    .iter()
                    .find(|(k, _)| *k == v)
                    .map(|(_, s)| s.to_string())
            }
        };
        assert_eq!(Lang::from_locale(env(&[("LANG", "ja_JP.UTF-8")])), Lang::Ja);
        assert_eq!(
            Lang::from_locale(env(&[("LC_ALL", "C"), ("LANG", "ja_JP.UTF-8")])),
            Lang::En
        );
        assert_eq!(
            Lang::from_locale(env(&[
                ("LC_ALL", ""),
                ("LC_MESSAGES", "ja_JP"),
                ("LANG", "en_US")
            ])),
            Lang::Ja
        );
        assert_eq!(Lang::from_locale(env(&[])), Lang::En);
    }

    #[test]
    fn parse_takes_ja_and_en_only() {
        assert_eq!(Lang::parse("JA"), Ok(Lang::Ja));
        assert_eq!(Lang::parse("en"), Ok(Lang::En));
        assert!(Lang::parse("fr").unwrap_err().contains("ja or en"));
    }

    #[test]
    fn fill_replaces_named_placeholders_in_the_current_language() {
        let t = Tr::new("{n} frames at {t} s", "{t} 秒に {n} フレーム");
        set_lang(Lang::Ja);
        assert_eq!(t.fill(&[("n", &3), ("t", &"4.3")]), "4.3 秒に 3 フレーム");
        set_lang(Lang::En);
        assert_eq!(t.fill(&[("n", &3), ("t", &"4.3")]), "3 frames at 4.3 s");
        assert_eq!(Tr::placeholders(t.ja), vec!["n", "t"]);
    }
}
