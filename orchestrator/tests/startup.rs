//! The cache of unpacked FMUs and SSPs: concurrent runs of the shipped system
//! with an empty cache, the cache off, a changed archive at the same path, a damaged cache
//! folder, and one FMU's content loaded twice in one process.
//! Needs the packed FMUs (`scripts/package.sh`).

mod common;
use common::{boomsim_env, root, ssp};
use cosim::archive::Cache;
use cosim::fmu::{Fmu, HOST};
use std::path::{Path, PathBuf};
use std::process::Command;

fn fmu(name: &str) -> PathBuf {
    let p = root().join("target/fmu").join(format!("{name}.fmu"));
    assert!(
        p.exists(),
        "{} is missing: run scripts/package.sh first",
        p.display()
    );
    p
}

/// The names in `dir`, sorted.
fn names(dir: &Path) -> Vec<String> {
    let mut n: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    n.sort();
    n
}

/// Ten steps of a fresh instance of `fmu`: the output `tip_upper` (Boom) or `F_mid[4]`.
fn steps(fmu: &std::sync::Arc<Fmu>, name: &str) -> Vec<f64> {
    let out = fmu
        .variable("tip_upper")
        .or_else(|_| fmu.variable("F_mid[4]"))
        .unwrap()
        .vr;
    let mut inst = cosim::instance::Instance::new(fmu, name).unwrap();
    inst.setup_experiment(0.0, Some(1.0)).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    (0..10)
        .map(|n| {
            let end = inst.do_step(n as f64 * 0.01, 0.01).unwrap();
            assert_eq!(end, cosim::instance::StepEnd::Completed);
            let mut y = [0.0];
            inst.get_real(&[out], &mut y).unwrap();
            y[0]
        })
        .collect()
}

#[test]
fn four_concurrent_runs_with_an_empty_cache_agree_and_so_do_warm_and_uncached_runs() {
    let tmp = tempfile::tempdir().unwrap();
    let cache = tmp.path().join("cache");
    let cache_env = cache.to_str().unwrap();
    let system = ssp();
    let run = |out: &Path, cache: &str| {
        Command::new(env!("CARGO_BIN_EXE_boomsim"))
            .args(["run", system.to_str().unwrap(), "--stop-time", "2", "--out"])
            .arg(out)
            .env("COSIM_FMU_CACHE", cache)
            .spawn()
            .unwrap()
    };
    let outs: Vec<PathBuf> = (0..4)
        .map(|k| tmp.path().join(format!("run{k}.csv")))
        .collect();
    let children: Vec<_> = outs.iter().map(|o| run(o, cache_env)).collect();
    for (k, mut c) in children.into_iter().enumerate() {
        assert!(c.wait().unwrap().success(), "concurrent run {k} failed");
    }
    let first = std::fs::read(&outs[0]).unwrap();
    assert!(first.len() > 1000);
    for o in &outs[1..] {
        assert!(
            std::fs::read(o).unwrap() == first,
            "{} differs",
            o.display()
        );
    }
    // one folder per content (the SSP and its two FMUs), nothing half-written left behind
    let folders = names(&cache);
    assert_eq!(folders.len(), 3, "{folders:?}");
    assert_eq!(folders.iter().filter(|f| f.ends_with("-all")).count(), 1);
    let host = format!("-{}", HOST.tag);
    assert_eq!(folders.iter().filter(|f| f.ends_with(&host)).count(), 2);
    // only what the host needs: no other platform's binaries, no documentation
    for f in folders.iter().filter(|f| f.ends_with(&host)) {
        let dir = cache.join(f);
        assert_eq!(names(&dir.join("binaries")), [HOST.folder]);
        assert!(!dir.join("documentation").exists());
    }
    // warm, and with the cache off: the same results
    for (name, setting) in [("warm", cache_env), ("off", "off")] {
        let out = tmp.path().join(format!("{name}.csv"));
        assert!(run(&out, setting).wait().unwrap().success(), "{name}");
        assert!(std::fs::read(&out).unwrap() == first, "{name} differs");
    }
    assert_eq!(names(&cache), folders, "a warm run adds nothing");
}

#[test]
fn a_changed_fmu_at_the_same_path_and_time_is_unpacked_anew() {
    let tmp = tempfile::tempdir().unwrap();
    let cache = Cache::Dir(tmp.path().join("cache"));
    let path = tmp.path().join("model.fmu");
    std::fs::copy(fmu("PipelineForce"), &path).unwrap();
    let stamp = std::fs::metadata(&path).unwrap().modified().unwrap();
    let old = Fmu::open_in(&path, &cache).unwrap();
    assert_eq!(old.md.model_identifier, "PipelineForce");
    let old_dir = old.directory().to_path_buf();
    drop(old);
    // another build at the same path, with the same modification time
    std::fs::copy(fmu("Boom"), &path).unwrap();
    let f = std::fs::File::options().write(true).open(&path).unwrap();
    f.set_modified(stamp).unwrap();
    drop(f);
    let new = Fmu::open_in(&path, &cache).unwrap();
    assert_eq!(new.md.model_identifier, "Boom");
    assert_ne!(new.directory(), old_dir);
    assert!(new.directory().join(HOST.library("Boom")).exists());
    assert!(!steps(&new, "b").is_empty());
}

/// Damage done to a cache folder.
type Harm<'a> = dyn Fn(&Path) + 'a;

#[test]
fn a_damaged_cache_folder_is_not_used() {
    let tmp = tempfile::tempdir().unwrap();
    let cache = Cache::Dir(tmp.path().join("cache"));
    let path = fmu("Boom");
    let reference = {
        let f = Fmu::open_in(&path, &Cache::Off).unwrap();
        steps(&f, "reference")
    };
    let lib = HOST.library("Boom");
    let damage: [(&str, &Harm); 3] = [
        ("binary missing", &|d| {
            std::fs::remove_file(d.join(&lib)).unwrap()
        }),
        ("binary truncated", &|d| {
            let f = std::fs::File::options().write(true).open(d.join(&lib));
            // a read-only file: root may write it anyway, others make it writable first
            let f = f.unwrap_or_else(|_| {
                let mut p = std::fs::metadata(d.join(&lib)).unwrap().permissions();
                #[allow(clippy::permissions_set_readonly_false)]
                p.set_readonly(false);
                std::fs::set_permissions(d.join(&lib), p).unwrap();
                std::fs::File::options()
                    .write(true)
                    .open(d.join(&lib))
                    .unwrap()
            });
            f.set_len(4096).unwrap();
        }),
        ("listing missing", &|d| {
            std::fs::remove_file(d.join(".cosim-unpacked")).unwrap()
        }),
    ];
    let mut seen = vec![];
    for (what, harm) in damage {
        let dir = {
            let f = Fmu::open_in(&path, &cache).unwrap();
            assert_eq!(steps(&f, what), reference, "{what}: before the damage");
            f.directory().to_path_buf()
        };
        assert!(
            !seen.contains(&dir),
            "{what}: a damaged folder was used again"
        );
        harm(&dir);
        seen.push(dir.clone());
        let f = Fmu::open_in(&path, &cache).unwrap();
        assert_ne!(f.directory(), dir, "{what}");
        assert_eq!(steps(&f, what), reference, "{what}: after the damage");
        assert!(dir.exists(), "{what}: the damaged folder is left alone");
    }
}

#[test]
fn one_fmu_loaded_twice_in_a_process_gets_two_libraries_and_both_work() {
    let tmp = tempfile::tempdir().unwrap();
    let cache = Cache::Dir(tmp.path().join("cache"));
    let path = fmu("Boom");
    let copy = tmp.path().join("copy of Boom.fmu");
    std::fs::copy(&path, &copy).unwrap();
    let a = Fmu::open_in(&path, &cache).unwrap();
    let b = Fmu::open_in(&path, &cache).unwrap();
    let c = Fmu::open_in(&copy, &cache).unwrap();
    assert!(a.directory().starts_with(tmp.path().join("cache")));
    assert_ne!(
        a.directory(),
        b.directory(),
        "the second open unpacks privately"
    );
    assert_ne!(
        a.directory(),
        c.directory(),
        "so does the same content at another path"
    );
    let r = steps(&a, "a");
    assert_eq!(steps(&b, "b"), r);
    assert_eq!(steps(&c, "c"), r);
    let shared = a.directory().to_path_buf();
    let private = b.directory().to_path_buf();
    drop((a, b, c));
    assert!(!private.exists(), "a private unpack goes with its FMU");
    assert_eq!(Fmu::open_in(&path, &cache).unwrap().directory(), shared);
}

#[test]
fn two_components_of_one_fmu_run_side_by_side() {
    let tmp = tempfile::tempdir().unwrap();
    let pf = fmu("PipelineForce");
    let copy = tmp.path().join("PipelineForce copy.fmu");
    std::fs::copy(&pf, &copy).unwrap();
    let component = |name: &str, source: &Path| {
        format!(
            r#"<ssd:Component name="{name}" source="{}"/>"#,
            source.display()
        )
    };
    let ssd = format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="twins">
  <ssd:System name="twins"><ssd:Elements>{}{}{}</ssd:Elements></ssd:System>
</ssd:SystemStructureDescription>"#,
        component("a", &pf),
        component("b", &pf),
        component("c", &copy)
    );
    let ssd_path = tmp.path().join("twins.ssd");
    std::fs::write(&ssd_path, ssd).unwrap();
    let out = tmp.path().join("twins.csv");
    let cache = tmp.path().join("cache");
    let o = boomsim_env(
        &[
            "run",
            ssd_path.to_str().unwrap(),
            "--step",
            "0.01",
            "--stop-time",
            "1",
            "--output",
            "a.F_mid[4],b.F_mid[4],c.F_mid[4]",
            "--out",
            out.to_str().unwrap(),
        ],
        &[("COSIM_FMU_CACHE", cache.to_str().unwrap())],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(
        text.starts_with("time,a.F_mid[4],b.F_mid[4],c.F_mid[4]\n"),
        "{text:.200}"
    );
    let rows: Vec<&str> = text.lines().skip(1).collect();
    assert_eq!(rows.len(), 101);
    for row in rows {
        let v: Vec<&str> = row.split(',').collect();
        assert!(v[1] == v[2] && v[2] == v[3], "{row}");
    }
}
