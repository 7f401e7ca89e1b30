// groundvib: the version of the JS API, the element and the package, which is the crates'
// workspace version (Cargo.toml [workspace.package] version; scripts/package.mjs refuses to
// build the package when the two differ).

/** The version of this build of groundvib ("0.1.0"). */
export const VERSION = "0.1.0";
