//! The C header of one export, generated with cbindgen in the exporting crate's build script:
//!
//! ```no_run
//! // build.rs of a crate that calls `liestab::export_c!(FrontWheelCar, prefix = "car")`
//! use liestab::models::FrontWheelCar;
//! liestab_ffi::header::Header::new(&FrontWheelCar, "car")
//!     .generate()
//!     .expect("the header")
//!     .write("include/car.h")
//!     .expect("written");
//! ```
//!
//! cbindgen reads source files and does not expand macros (its `parse.expand` runs
//! `cargo rustc -Zunpretty=expanded`, which needs a nightly compiler or `RUSTC_BOOTSTRAP`), so
//! it would not see what `export_c!` generates. Instead the generator that `export_c!` runs
//! (`liestab_symbolic::c_abi`) emits the same functions here once more, with the dimensions
//! as literals read from the system's constants, beside the source of [`Status`] and
//! [`Settings`] (this crate's own files, as they are): cbindgen parses that one file on
//! stable Rust. The header therefore declares exactly what the macro exports, as long as the
//! prefix and float type given here are the macro's.
//!
//! [`Status`]: crate::Status
//! [`Settings`]: crate::Settings

use std::fmt;
use std::path::{Path, PathBuf};

use liestab_runtime::ControlAffine;
use liestab_symbolic::c_abi::{
    emit_functions, header_constants, prefix_docs, Export, Float, Names, Types,
};

/// The header of one `export_c!`: its prefix, float type and the system's names.
#[derive(Clone, Debug)]
pub struct Header {
    export: Export,
    names: Names,
    states: usize,
    inputs: usize,
}

/// A header that could not be generated or written.
#[derive(Debug)]
pub enum HeaderError {
    /// cbindgen refused the source (a bug of the generator).
    Cbindgen(String),
    /// Reading or writing a file failed.
    Io(PathBuf, std::io::Error),
}

impl fmt::Display for HeaderError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            HeaderError::Cbindgen(e) => write!(f, "cbindgen: {e}"),
            HeaderError::Io(path, e) => write!(f, "{}: {e}", path.display()),
        }
    }
}

impl std::error::Error for HeaderError {}

/// A generated header's text.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Generated(pub String);

impl Generated {
    /// Writes the header to `path` (creating its folder), only if its content changed (so
    /// that C builds depending on it are not redone).
    ///
    /// # Errors
    /// [`HeaderError::Io`].
    pub fn write(&self, path: impl AsRef<Path>) -> Result<(), HeaderError> {
        let path = path.as_ref();
        if std::fs::read_to_string(path).is_ok_and(|old| old == self.0) {
            return Ok(());
        }
        let io = |e| HeaderError::Io(path.to_path_buf(), e);
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(io)?;
        }
        std::fs::write(path, &self.0).map_err(io)
    }
}

impl Header {
    /// The header of `export_c!(S, prefix = "<prefix>")` (in `f64`; see [`Header::f32`]).
    pub fn new<S: ControlAffine<N, M>, const N: usize, const M: usize>(
        _system: &S,
        prefix: &str,
    ) -> Header {
        let strings = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        let names = Names {
            states: strings(&S::STATE_NAMES),
            inputs: strings(&S::FIELD_NAMES),
            columns: strings(&S::COLUMN_NAMES),
            field_formulas: S::FIELD_FORMULAS.iter().map(|f| strings(f)).collect(),
            frame_formulas: S::FRAME_FORMULAS.iter().map(|f| strings(f)).collect(),
        };
        // The system's type only appears in the functions' bodies, which cbindgen skips.
        let export = Export {
            system: syn::parse_quote!(System),
            prefix: prefix.to_string(),
            float: Float::F64,
            value: None,
        };
        Header { export, names, states: N, inputs: M }
    }

    /// For `export_c!(.., float = f32)`.
    pub fn f32(mut self) -> Header {
        self.export.float = Float::F32;
        self
    }

    /// The Rust source cbindgen reads: the status and settings as this crate defines them,
    /// the opaque handle, the constants and the functions.
    pub fn source(&self) -> String {
        let types = Types::literal(&self.export, self.states, self.inputs);
        let prelude = &types.prelude;
        let constants = header_constants(&self.export, &self.names);
        let functions = emit_functions(&self.export, &types);
        let generated = quote::quote! { #prelude #constants #functions };
        // Without their module comments (inner attributes cannot follow items).
        let items = |file: &str| {
            file.lines().filter(|l| !l.starts_with("//!")).collect::<Vec<_>>().join("\n")
        };
        let (status, settings) =
            (items(include_str!("status.rs")), items(include_str!("settings.rs")));
        let text = format!("{status}\n{settings}\n{generated}\n");
        // Only the docs have code spans: the C names there.
        prefix_docs(&text, &self.export.prefix)
    }

    /// Runs cbindgen on [`Header::source`].
    ///
    /// # Errors
    /// [`HeaderError`] if the source cannot be written to a temporary file or cbindgen
    /// refuses it.
    pub fn generate(&self) -> Result<Generated, HeaderError> {
        let dir = std::env::var_os("OUT_DIR").map_or_else(std::env::temp_dir, PathBuf::from);
        let file =
            dir.join(format!("liestab-ffi-{}-{}.rs", self.export.prefix, std::process::id()));
        std::fs::write(&file, self.source()).map_err(|e| HeaderError::Io(file.clone(), e))?;
        let generated =
            cbindgen::Builder::new().with_config(self.config()).with_src(&file).generate();
        let _ = std::fs::remove_file(&file);
        let bindings = generated.map_err(|e| HeaderError::Cbindgen(e.to_string()))?;
        let mut out = Vec::new();
        bindings.write(&mut out);
        Ok(Generated(String::from_utf8_lossy(&out).into_owned()))
    }

    /// C (with `extern "C"` for C++), the status and settings renamed for the prefix.
    fn config(&self) -> cbindgen::Config {
        let prefix = &self.export.prefix;
        let mut config = cbindgen::Config {
            language: cbindgen::Language::C,
            cpp_compat: true,
            usize_is_size_t: true,
            include_guard: Some(format!("{}_H", prefix.to_uppercase())),
            header: Some(format!(
                "/* The C ABI of liestab's controller `{prefix}` ({}): generated by liestab-ffi \
                 with cbindgen from `liestab::export_c!`; do not edit. */",
                match self.export.float {
                    Float::F32 => "float",
                    Float::F64 => "double",
                }
            )),
            ..cbindgen::Config::default()
        };
        let rename = &mut config.export.rename;
        rename.insert("Status".into(), format!("{prefix}_status"));
        rename.insert(
            format!("Settings_{}__{}", self.states, self.inputs),
            format!("{prefix}_settings"),
        );
        config.enumeration.prefix_with_name = true;
        config.enumeration.rename_variants = cbindgen::RenameRule::ScreamingSnakeCase;
        config
    }
}
