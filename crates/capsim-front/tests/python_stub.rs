//! The Python stub (`capsim/_capsim.pyi`) is the one generated from the key declarations: a
//! key added to a struct of keys appears in the IDE's signature, and a stale stub fails here.
//! `CAPSIM_WRITE_STUB=1 cargo test -p capsim-front --test python_stub` rewrites the file.

use std::path::Path;

#[test]
fn the_stub_in_the_package_is_generated_from_the_keys() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../capsim-py/python/capsim/_capsim.pyi");
    let generated = capsim_front::stub::python_stub();
    if std::env::var_os("CAPSIM_WRITE_STUB").is_some() {
        std::fs::write(&path, &generated).expect("writes the stub");
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == generated,
        "{} is stale: CAPSIM_WRITE_STUB=1 cargo test -p capsim-front --test python_stub",
        path.display()
    );
    // Every key of both structs is a keyword of the stub, with its type.
    for key in [
        "ca_g: float | None",
        "label_axis: Sequence[float] | None",
        "degree: int | None",
    ] {
        assert!(generated.contains(key), "{key}");
    }
    for key in [
        "fold_degrees: Sequence[int] | None",
        "full_turn: bool = False",
        "t_max: float | None",
    ] {
        assert!(generated.contains(key), "{key}");
    }
}
