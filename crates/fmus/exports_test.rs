// The check that a face's binary exports exactly the names of its function
// table, included by `tests/exports.rs` of each crate under crates/fmus
// after it defines `LIB` (the cdylib's name) and `SYMBOLS` (the face's
// `EXPORTED_SYMBOLS`).
//
// Cargo builds a test's package's library before the test when it is an
// rlib (a cdylib alone is never built by `cargo test`), and rustc writes
// every crate type of the library in that one compile: so each of these
// packages is `crate-type = ["cdylib", "rlib"]`, and its cdylib lands in
// the folder of the test binary (`target/<profile>/deps/lib<LIB>.so`; a
// cdylib's name has no hash), whatever the target folder and triple.
// `cargo build` copies it one folder up, `cargo test` does not, so the
// copy there may be stale. `nm -D --defined-only` lists what its dynamic symbol table
// defines, as a host's dlsym sees it.

use std::collections::BTreeSet;
use std::path::PathBuf;
use std::process::Command;

/// The cdylib of this package, beside the test binary.
fn cdylib() -> PathBuf {
    let exe = std::env::current_exe().expect("the test binary's path");
    let deps = exe.parent().expect("the test binary is in <target>/<profile>/deps");
    let name = format!(
        "{}{LIB}{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    );
    deps.join(name)
}

/// The names of the symbols the binary at `path` defines for the dynamic
/// linker.
fn defined_exports(path: &std::path::Path) -> BTreeSet<String> {
    let out = Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(path)
        .output()
        .unwrap_or_else(|e| panic!("running nm -D on {} (binutils): {e}", path.display()));
    assert!(
        out.status.success(),
        "nm -D {}: {}",
        path.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| l.split_whitespace().last())
        .map(str::to_owned)
        .collect()
}

#[test]
fn the_binary_exports_exactly_the_function_table() {
    let so = cdylib();
    assert!(so.is_file(), "{} was not built", so.display());
    let exported = defined_exports(&so);
    let table: BTreeSet<String> = SYMBOLS.iter().map(|s| s.to_string()).collect();
    assert_eq!(table.len(), SYMBOLS.len(), "a name is twice in the table");
    let missing: Vec<_> = table.difference(&exported).collect();
    let extra: Vec<_> = exported.difference(&table).collect();
    assert!(
        missing.is_empty() && extra.is_empty(),
        "{}: in the table but not exported: {missing:?}; exported but not in the table: {extra:?}",
        so.display()
    );
}
