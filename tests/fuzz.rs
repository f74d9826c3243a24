//! Fuzzing of every parser of user input, on stable Rust: style TOML, `.hair` files, OBJ
//! heads, scalp-mask images and the command line's compound values.
//!
//! Each parser gets inputs mutated from its corpus in `tests/fuzz/` by a seeded generator,
//! so a run is reproducible from its seed. An input passes when the parser returns, with a
//! value or an error, without a panic, within the hang limit, and without live heap past
//! the memory cap (an allocation past it fails, which aborts the run).
//!
//! - `AFROHAIR_FUZZ_INPUTS=N`: inputs per parser (default 3000, CI's budget).
//! - `AFROHAIR_FUZZ_SEED=S`: the generator's seed (default 1).
//! - `AFROHAIR_FUZZ_TRACE=1`: print each input's number before it runs (to find the one
//!   that aborted).
//!
//! The long run (docs/RELIABILITY.md): `AFROHAIR_FUZZ_INPUTS=200000 cargo test --test fuzz
//! -- --nocapture`, 1,000,000 inputs in all.

use afrohair::model::hair_file::HairModel;
use afrohair::model::head::Head;
use afrohair::model::obj_head::{self, HeadMesh};
use afrohair::style::values;
use std::alloc::{GlobalAlloc, Layout, System};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// Live heap the parsers may hold at once, all fuzz tests together.
const MEMORY_CAP: usize = 1 << 30;
/// An input that runs longer than this is a hang.
const HANG: Duration = Duration::from_secs(60);

/// The system allocator, refusing past [`MEMORY_CAP`] and keeping the peak.
struct Capped;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Capped {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let live = LIVE.fetch_add(layout.size(), Ordering::Relaxed) + layout.size();
        if live > MEMORY_CAP {
            LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
            return std::ptr::null_mut();
        }
        PEAK.fetch_max(live, Ordering::Relaxed);
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
        System.dealloc(ptr, layout)
    }
}

#[global_allocator]
static ALLOCATOR: Capped = Capped;

/// splitmix64: small, fast and the same everywhere.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
}

/// Numbers that break careless parsers.
const NUMBERS: &[&str] = &[
    "0",
    "-0",
    "-1",
    "1",
    "2",
    "3",
    "nan",
    "NaN",
    "inf",
    "-inf",
    "1e309",
    "-1e309",
    "1e-45",
    "4294967295",
    "4294967296",
    "18446744073709551616",
    "2147483648",
    "65535",
    "65536",
    "99999999999999999999",
    "0.5",
    "1e6",
    "1e9",
    "-1e9",
    "3.4e38",
    "0x10",
    "1_000",
    "",
];
/// Whole values and keys that TOML and our files take.
const TOKENS: &[&str] = &[
    "[[layer]]",
    "[curly]",
    "[braids]",
    "[straight]",
    "[head]",
    "[shadows]",
    "[camera]",
    "[color]",
    "[illumination]",
    "[[light]]",
    "[layer.region]",
    "[imported]",
    "=",
    "\"\"",
    "[]",
    "[1, 2]",
    "[0, 0, 0]",
    "{}",
    "true",
    "\n",
    "#",
    "\"x\"",
    ",",
    ":",
    "/",
    "f",
    "v",
    "vt",
    "vn",
    "l",
    "o",
    "g",
    "mtllib x.mtl",
    "usemtl x",
    "s 1",
    "dir:",
    "point:",
    "=",
];
/// 32-bit values for binary formats' counts and flags.
const WORDS: &[u32] = &[
    0,
    1,
    2,
    3,
    0x7f,
    0x80,
    0xff,
    0x100,
    0xffff,
    0x10000,
    0x7fff_ffff,
    0x8000_0000,
    0xffff_ffff,
    0x7f80_0000,
    0x7fc0_0000,
    0xff80_0000,
    1 << 24,
    31,
];

/// One to four stacked mutations of `seed`, spliced with `other` at times.
fn mutate(rng: &mut Rng, seed: &[u8], other: &[u8], text: bool) -> Vec<u8> {
    let mut b = seed.to_vec();
    for _ in 0..1 + rng.below(4) {
        let len = b.len();
        let at = rng.below(len + 1);
        match rng.below(if text { 12 } else { 9 }) {
            0 if len > 0 => {
                let i = rng.below(len);
                b[i] ^= 1 << rng.below(8);
            }
            1 if len > 0 => {
                let i = rng.below(len);
                b[i] = *rng.pick(&[0u8, 0xff, 0x7f, 0x80, b'0', b'9', b'-', b'.', b'"']);
            }
            2 => {
                let n = 1 + rng.below(8);
                let bytes: Vec<u8> = (0..n).map(|_| rng.next() as u8).collect();
                b.splice(at..at, bytes);
            }
            3 if len > 0 => {
                let end = (at + 1 + rng.below(64)).min(len);
                b.drain(at.min(end)..end);
            }
            4 if len > 0 => {
                let start = rng.below(len);
                let end = (start + 1 + rng.below(256)).min(len);
                let piece = b[start..end].to_vec();
                for _ in 0..1 + rng.below(3) {
                    b.splice(at..at, piece.iter().copied());
                }
            }
            5 if !other.is_empty() => {
                let cut = rng.below(other.len());
                b.truncate(at);
                b.extend_from_slice(&other[cut..]);
            }
            6 if len >= 4 => {
                let i = rng.below(len - 3);
                b[i..i + 4].copy_from_slice(&rng.pick(WORDS).to_le_bytes());
            }
            7 if len >= 2 => {
                let i = rng.below(len - 1);
                let w = *rng.pick(WORDS) as u16;
                b[i..i + 2].copy_from_slice(&w.to_le_bytes());
            }
            8 => b.truncate(at),
            // Text only: numbers, tokens and lines.
            9 => replace_number(rng, &mut b),
            10 => {
                let t = rng.pick(TOKENS).as_bytes();
                b.splice(at..at, t.iter().copied());
            }
            _ => {
                let lines: Vec<&[u8]> = b.split(|&c| c == b'\n').collect();
                if lines.len() > 1 {
                    let (i, j) = (rng.below(lines.len()), rng.below(lines.len()));
                    let mut out: Vec<Vec<u8>> = lines.iter().map(|l| l.to_vec()).collect();
                    match rng.below(3) {
                        0 => out.swap(i, j),
                        1 => {
                            let l = out[i].clone();
                            out.insert(j, l);
                        }
                        _ => {
                            out.remove(i);
                        }
                    }
                    b = out.join(&b'\n');
                }
            }
        }
    }
    b
}

/// Replaces one run of digits (with its sign, point and exponent) by a hostile number.
fn replace_number(rng: &mut Rng, b: &mut Vec<u8>) {
    let starts: Vec<usize> = (0..b.len())
        .filter(|&i| b[i].is_ascii_digit() && (i == 0 || !b[i - 1].is_ascii_alphanumeric()))
        .collect();
    if starts.is_empty() {
        return;
    }
    let start = *rng.pick(&starts);
    let mut end = start;
    while end < b.len() && (b[end].is_ascii_alphanumeric() || b"._+-".contains(&b[end])) {
        end += 1;
    }
    b.splice(start..end, rng.pick(NUMBERS).bytes());
}

/// The corpus of one parser: every file under `tests/fuzz/NAME` and the extra folders.
fn corpus(name: &str, extra: &[&str]) -> Vec<(PathBuf, Vec<u8>)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    for dir in
        std::iter::once(format!("tests/fuzz/{name}")).chain(extra.iter().map(|s| s.to_string()))
    {
        let mut entries: Vec<PathBuf> = std::fs::read_dir(root.join(&dir))
            .unwrap_or_else(|e| panic!("{dir}: {e}"))
            .map(|e| e.unwrap().path())
            .filter(|p| p.is_file())
            .collect();
        entries.sort();
        for p in entries {
            let bytes = std::fs::read(&p).unwrap();
            files.push((p, bytes));
        }
    }
    assert!(!files.is_empty(), "no corpus for {name}");
    files
}

fn budget() -> u64 {
    std::env::var("AFROHAIR_FUZZ_INPUTS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(3000)
}

fn seed() -> u64 {
    std::env::var("AFROHAIR_FUZZ_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1)
}

/// Runs `parse` on the corpus, then on `budget()` mutated inputs. A panic saves the input
/// under the target's temporary folder and fails the test with its path; a hang or a
/// heap past the cap ends the process.
fn fuzz(name: &str, extra: &[&str], text: bool, parse: impl Fn(&[u8]) -> bool) {
    let files = corpus(name, extra);
    let n = budget();
    let trace = std::env::var("AFROHAIR_FUZZ_TRACE").is_ok_and(|v| v == "1");
    let done = Arc::new(AtomicU64::new(0));
    let finished = Arc::new(AtomicBool::new(false));
    let watchdog = {
        let (done, finished, name) = (done.clone(), finished.clone(), name.to_string());
        std::thread::spawn(move || {
            let mut last = (u64::MAX, Instant::now());
            while !finished.load(Ordering::Relaxed) {
                std::thread::sleep(Duration::from_millis(200));
                let d = done.load(Ordering::Relaxed);
                if d != last.0 {
                    last = (d, Instant::now());
                } else if last.1.elapsed() > HANG {
                    eprintln!(
                        "fuzz {name}: input {d} (seed {}) has run past {HANG:?}: a hang",
                        seed()
                    );
                    std::process::abort();
                }
            }
        })
    };
    let mut rng = Rng(seed() ^ name.bytes().fold(0, |h, c| h * 31 + c as u64));
    // Panics are expected to be absent; when one comes, its message is printed once.
    let mut accepted = 0u64;
    let inputs = (0..files.len() as u64 + n).map(|i| {
        if (i as usize) < files.len() {
            files[i as usize].1.clone()
        } else {
            let (_, a) = rng.pick(&files).clone();
            let (_, b) = rng.pick(&files).clone();
            mutate(&mut rng, &a, &b, text)
        }
    });
    for (i, input) in inputs.enumerate() {
        if trace {
            eprintln!("fuzz {name}: input {i}");
        }
        let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| parse(&input)));
        match outcome {
            Ok(ok) => accepted += ok as u64,
            Err(_) => {
                finished.store(true, Ordering::Relaxed);
                let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("fuzz-failures");
                std::fs::create_dir_all(&dir).unwrap();
                let path = dir.join(format!("{name}-seed{}-input{i}", seed()));
                std::fs::write(&path, &input).unwrap();
                panic!(
                    "fuzz {name}: input {i} (seed {}) panicked the parser; it is saved as {}",
                    seed(),
                    path.display()
                );
            }
        }
        done.fetch_add(1, Ordering::Relaxed);
    }
    finished.store(true, Ordering::Relaxed);
    watchdog.join().unwrap();
    let total = files.len() as u64 + n;
    eprintln!(
        "fuzz {name}: {total} inputs ({} corpus, {n} mutated, seed {}), {accepted} accepted, \
         {} rejected with an error, no panic, no hang; live heap peak so far (all fuzz \
         tests together) {} KiB of the {} MiB cap",
        files.len(),
        seed(),
        total - accepted,
        PEAK.load(Ordering::Relaxed) >> 10,
        MEMORY_CAP >> 20
    );
    // Mutation must still reach valid inputs, or the fuzzer only tests the first error.
    assert!(accepted > 0, "fuzz {name}: no input was accepted");
    assert!(accepted < total, "fuzz {name}: no input was rejected");
}

#[test]
fn style_files() {
    fuzz("style", &["tests/malformed", "styles"], true, |b| {
        let text = String::from_utf8_lossy(b);
        afrohair::style::file::parse(&text, "fuzz.toml").is_ok()
    });
}

#[test]
fn hair_files() {
    fuzz("hair", &[], false, |b| {
        HairModel::from_bytes(b, "fuzz.hair").is_ok()
    });
}

/// Placement for the corpus's spheres: metres, +y up, as the built-in head.
fn placement() -> HeadMesh {
    HeadMesh {
        obj: afrohair::model::obj_head::ObjSource::File("fuzz.obj".into()),
        mask: None,
        scale: 1.0,
        offset: glam::Vec3::ZERO,
        z_up: false,
    }
}

#[test]
fn obj_heads() {
    fuzz("obj", &[], true, |b| {
        obj_head::parse(b, "fuzz.obj", None, &placement(), Head::default()).is_ok()
    });
}

#[test]
fn scalp_masks() {
    let sphere = std::fs::read(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz/obj/sphere-quads-no-normals.obj"),
    )
    .unwrap();
    fuzz("mask", &[], false, |b| {
        obj_head::parse(
            &sphere,
            "fuzz.obj",
            Some(("fuzz.png", b)),
            &placement(),
            Head::default(),
        )
        .is_ok()
    });
}

#[test]
fn command_line_values() {
    fuzz("cli", &[], true, |b| {
        // An input is `KIND VALUE`: the kind picks the parser, the rest is its argument.
        let text = String::from_utf8_lossy(b);
        let (kind, value) = text.split_once(' ').unwrap_or(("", &text));
        match kind {
            "vec3" => values::parse_vec3(value).is_ok(),
            "light" => values::parse_light(value).is_ok(),
            "move" => values::parse_move(value).is_ok(),
            "sweep" => afrohair::sweep::Sweep::parse(value).is_ok(),
            // A mangled kind: every parser must still take the value in its stride.
            _ => {
                let any = [
                    values::parse_vec3(value).is_ok(),
                    values::parse_light(value).is_ok(),
                    values::parse_move(value).is_ok(),
                    afrohair::sweep::Sweep::parse(value).is_ok(),
                ];
                any.contains(&true)
            }
        }
    });
}
