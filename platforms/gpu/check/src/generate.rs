//! The generator of `platforms/gpu/generated/`: naga translates the library through the
//! self-check kernel (naga's GLSL writer needs an entry point), and the functions are
//! cut out of each translation.
//!
//! Each translation is naga's output for `trisample.wgsl` + `trisample_check.wgsl`,
//! split into three parts at the first and the last line that belong to the
//! self-check kernel: the *preamble* (version, extensions, the kernel's bindings), the
//! *library* (every `trisample_*` function and the helpers naga adds) and the *kernel*
//! (`trisample_check_*`). The shipped file is a header comment and the library part;
//! [`Translation::reassemble`] puts the kernel back around the shipped text so that a
//! test can compile and run what is shipped.

use naga::back::{glsl, hlsl, msl, spv};
use naga::valid::{Capabilities, ModuleInfo, ValidationFlags, Validator};

/// The generated files, by name in `generated/`.
pub const FILES: [&str; 4] = [
    "trisample.glsl",
    "trisample.hlsl",
    "trisample.metal",
    "trisample_check.spv",
];

/// The self-check kernel's entry point.
pub const ENTRY: &str = "trisample_check_main";

/// One text translation split around the library.
#[derive(Clone, Debug)]
pub struct Translation {
    /// What comes before the library (version line, kernel bindings).
    pub preamble: String,
    /// The library's functions.
    pub library: String,
    /// The self-check kernel's functions and entry point.
    pub kernel: String,
}

impl Translation {
    /// The shipped file: a header then the library.
    pub fn shipped(&self, language: &str, comment: &str) -> String {
        format!(
            "{comment} trisample.wgsl translated to {language} by naga {NAGA_VERSION} \
             (platforms/gpu/generate.sh).\n\
             {comment} Generated: do not edit. The functions return the bits of the Rust crate\n\
             {comment} trisample's functions of the same name (docs/gpu.md).\n\n{}",
            self.library
        )
    }

    /// The preamble, `shipped` text and kernel again: a complete shader.
    pub fn reassemble(&self, shipped: &str) -> String {
        format!("{}{}{}", self.preamble, shipped, self.kernel)
    }
}

/// The naga version the lockfile pins (the header of every generated file names it).
pub const NAGA_VERSION: &str = "31";

/// Everything generated, in memory.
#[derive(Clone, Debug)]
pub struct Generated {
    /// GLSL 4.50.
    pub glsl: Translation,
    /// HLSL, shader model 5.1.
    pub hlsl: Translation,
    /// MSL 2.0.
    pub msl: Translation,
    /// The self-check kernel's SPIR-V.
    pub spv: Vec<u32>,
}

impl Generated {
    /// The contents of each file of [`FILES`], in that order.
    pub fn files(&self) -> [Vec<u8>; 4] {
        [
            self.glsl.shipped("GLSL 4.50", "//").into_bytes(),
            self.hlsl
                .shipped("HLSL (shader model 5.1)", "//")
                .into_bytes(),
            self.msl
                .shipped("Metal Shading Language 2.0", "//")
                .into_bytes(),
            crate::words_to_bytes(&self.spv),
        ]
    }
}

/// The library plus the self-check kernel, parsed and validated by naga.
pub fn module() -> (naga::Module, ModuleInfo) {
    let source = crate::check_kernel_wgsl();
    let module = naga::front::wgsl::parse_str(&source)
        .unwrap_or_else(|e| panic!("{}", e.emit_to_string(&source)));
    let info = validate(&module).unwrap_or_else(|e| panic!("naga validation: {e:?}"));
    (module, info)
}

/// naga's validation with every check and every capability.
pub fn validate(module: &naga::Module) -> Result<ModuleInfo, String> {
    Validator::new(ValidationFlags::all(), Capabilities::all())
        .validate(module)
        .map_err(|e| format!("{:?}", e.into_inner()))
}

/// Splits `text` at the first line of the library and the first line of the kernel.
fn split(
    text: &str,
    is_kernel_start: impl Fn(&str) -> bool,
    is_library_start: impl Fn(&str) -> bool,
) -> Translation {
    let lines: Vec<&str> = text.split_inclusive('\n').collect();
    let lib = lines
        .iter()
        .position(|l| is_library_start(l))
        .expect("no library in the translation");
    let ker = lines
        .iter()
        .position(|l| is_kernel_start(l))
        .expect("no kernel in the translation");
    assert!(lib < ker, "the kernel comes before the library");
    Translation {
        preamble: lines[..lib].concat(),
        library: lines[lib..ker].concat(),
        kernel: lines[ker..].concat(),
    }
}

fn is_function_of(line: &str, prefix: &str) -> bool {
    // A definition at column 0 (naga indents bodies): `type name(`.
    !line.starts_with([' ', '\t', '}', '#', '/'])
        && line
            .split('(')
            .next()
            .and_then(|head| head.split_whitespace().last())
            .is_some_and(|name| name.starts_with(prefix))
}

fn is_library_line(line: &str) -> bool {
    is_function_of(line, "trisample_") && !is_function_of(line, "trisample_check")
        || is_function_of(line, "naga_")
        || line.starts_with("struct ") && !line.contains("trisample_check")
}

/// naga's namer appends `_` to a name that ends in a digit (`trisample_sobol02_`): give
/// each `trisample_*` name its WGSL spelling back where that name is free.
pub fn restore_names(text: &str) -> String {
    let is_ident = |c: char| c.is_ascii_alphanumeric() || c == '_';
    let tokens: Vec<&str> = text
        .split_inclusive(|c: char| !is_ident(c))
        .flat_map(|t| {
            let cut = t.len()
                - t.chars()
                    .last()
                    .map_or(0, |c| if is_ident(c) { 0 } else { c.len_utf8() });
            [&t[..cut], &t[cut..]]
        })
        .collect();
    let used: std::collections::BTreeSet<&str> = tokens.iter().copied().collect();
    tokens
        .iter()
        .map(|&t| {
            let renamed = t.strip_suffix('_').filter(|base| {
                base.starts_with("trisample_")
                    && base.ends_with(|c: char| c.is_ascii_digit())
                    && !used.contains(base)
            });
            renamed.unwrap_or(t)
        })
        .collect()
}

/// Runs naga and splits its outputs.
pub fn generate() -> Generated {
    let (module, info) = module();
    let kernel = |l: &str| is_function_of(l, "trisample_check");
    let msl = restore_names(&msl_text(&module, &info));
    let mut msl = split(&msl, kernel, is_library_line);
    // The library needs metal_stdlib and `uint`: the preamble's first lines (up to the
    // kernel's own declarations).
    let header: String = msl
        .preamble
        .lines()
        .take_while(|l| !l.starts_with("struct ") && !l.starts_with("typedef "))
        .map(|l| format!("{l}\n"))
        .collect();
    msl.library = format!("{}{}", header.trim_end().to_owned() + "\n\n", msl.library);
    Generated {
        glsl: split(
            &restore_names(&glsl_text(&module, &info)),
            kernel,
            is_library_line,
        ),
        hlsl: split(
            &restore_names(&hlsl_text(&module, &info)),
            kernel,
            is_library_line,
        ),
        msl,
        spv: spv_words(&module, &info),
    }
}

/// naga's GLSL 4.50 for the whole self-check kernel.
pub fn glsl_text(module: &naga::Module, info: &ModuleInfo) -> String {
    // Explicit bindings, so that naga's GLSL front end (wgpu's GLSL path) can run the
    // reassembled kernel.
    let binding_map = (0..3)
        .map(|b| {
            (
                naga::ResourceBinding {
                    group: 0,
                    binding: b,
                },
                b as u8,
            )
        })
        .collect();
    let options = glsl::Options {
        version: glsl::Version::Desktop(450),
        writer_flags: glsl::WriterFlags::empty(),
        binding_map,
        ..Default::default()
    };
    let pipeline = glsl::PipelineOptions {
        shader_stage: naga::ShaderStage::Compute,
        entry_point: ENTRY.into(),
        multiview: None,
    };
    let mut out = String::new();
    let mut w = glsl::Writer::new(
        &mut out,
        module,
        info,
        &options,
        &pipeline,
        naga::proc::BoundsCheckPolicies::default(),
    )
    .expect("glsl writer");
    w.write().expect("glsl");
    out
}

/// naga's HLSL for the whole self-check kernel.
pub fn hlsl_text(module: &naga::Module, info: &ModuleInfo) -> String {
    let options = hlsl::Options {
        shader_model: hlsl::ShaderModel::V5_1,
        ..Default::default()
    };
    let pipeline = hlsl::PipelineOptions {
        entry_point: Some((naga::ShaderStage::Compute, ENTRY.into())),
        ..Default::default()
    };
    let mut out = String::new();
    hlsl::Writer::new(&mut out, &options, &pipeline)
        .write(module, info, None)
        .expect("hlsl");
    out
}

/// naga's MSL 2.0 for the whole self-check kernel.
pub fn msl_text(module: &naga::Module, info: &ModuleInfo) -> String {
    let options = msl::Options {
        lang_version: (2, 0),
        ..Default::default()
    };
    let pipeline = msl::PipelineOptions {
        entry_point: Some((naga::ShaderStage::Compute, ENTRY.into())),
        ..Default::default()
    };
    msl::write_string(module, info, &options, &pipeline)
        .expect("msl")
        .0
}

/// naga's SPIR-V (1.0) for the self-check kernel.
pub fn spv_words(module: &naga::Module, info: &ModuleInfo) -> Vec<u32> {
    let options = spv::Options {
        flags: spv::WriterFlags::empty(),
        ..Default::default()
    };
    let pipeline = spv::PipelineOptions {
        shader_stage: naga::ShaderStage::Compute,
        entry_point: ENTRY.into(),
    };
    spv::write_vec(module, info, &options, Some(&pipeline)).expect("spv")
}
