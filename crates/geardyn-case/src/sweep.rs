//! The plan of a sweep: `--vary KEY=LIST` options expanded into the cartesian product of
//! cases, numbered in a fixed order (the first `--vary` varies slowest), and the slice of it
//! that a `--shard i/N` runs.

use crate::error::{CaseError, CaseResult};

/// One `--vary` option: a key path and its values, as the `--set` text of each value.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Vary {
    /// Key path, e.g. `operating.speed_rpm`.
    pub key: String,
    /// The values, each as it is passed to `--set key=value`.
    pub values: Vec<String>,
}

/// Parses `KEY=v1,v2,...` or `KEY=start:stop:count` (count values evenly spaced from start to
/// stop inclusive).
pub fn parse_vary(arg: &str) -> CaseResult<Vary> {
    let fail = |message: String| CaseError::Usage(format!("--vary {arg}: {message}"));
    let (key, list) = arg.split_once('=').ok_or_else(|| {
        fail(
            "expected KEY=v1,v2,... or KEY=start:stop:count, e.g. --vary operating.speed_rpm=600:6000:10"
                .into(),
        )
    })?;
    let key = key.trim();
    if key.is_empty() || key.split('.').any(str::is_empty) {
        return Err(fail(format!("`{key}` is not a key path; write section.key")));
    }
    let list = list.trim();
    let values = if let Some(range) = parse_range(list).map_err(fail)? {
        range
    } else {
        let v: Vec<String> = list.split(',').map(|s| s.trim().to_string()).collect();
        if v.iter().any(String::is_empty) {
            return Err(fail("an empty value in the list; separate values by single commas".into()));
        }
        v
    };
    Ok(Vary { key: key.to_string(), values })
}

/// `start:stop:count` → the values, or None if the text is not of that form.
fn parse_range(list: &str) -> Result<Option<Vec<String>>, String> {
    let parts: Vec<&str> = list.split(':').collect();
    if parts.len() != 3 {
        return Ok(None);
    }
    let num =
        |s: &str| s.trim().parse::<f64>().map_err(|_| format!("`{s}` in start:stop:count is not a number"));
    let (start, stop) = (num(parts[0])?, num(parts[1])?);
    let count: usize =
        parts[2].trim().parse().map_err(|_| format!("count `{}` must be a whole number ≥ 1", parts[2]))?;
    if count == 0 || !start.is_finite() || !stop.is_finite() {
        return Err("start:stop:count needs finite start and stop and a count ≥ 1".into());
    }
    if count == 1 && start != stop {
        return Err("a count of 1 needs start = stop".into());
    }
    let step = if count > 1 { (stop - start) / (count - 1) as f64 } else { 0.0 };
    Ok(Some((0..count).map(|i| format_number(start + i as f64 * step)).collect()))
}

/// A float as TOML text that reads back to the same number (always with a decimal point or
/// exponent, so it is a TOML float).
fn format_number(x: f64) -> String {
    let s = format!("{x:?}");
    if s.contains(['.', 'e', 'E']) || s.contains("inf") || s.contains("NaN") {
        s
    } else {
        format!("{s}.0")
    }
}

/// One case of the sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct PlannedCase {
    /// Position in the full product, 0-based.
    pub index: usize,
    /// Stable identifier `c000123`.
    pub id: String,
    /// `(key, value)` overrides of this case, in `--vary` order.
    pub values: Vec<(String, String)>,
}

/// The cartesian product of the variations, the first varying slowest.
pub fn expand(varies: &[Vary]) -> Vec<PlannedCase> {
    let total: usize = varies.iter().map(|v| v.values.len()).product();
    let width = total.saturating_sub(1).to_string().len().max(6);
    (0..total)
        .map(|index| {
            let mut rest = index;
            let mut values = vec![(String::new(), String::new()); varies.len()];
            for (slot, v) in varies.iter().enumerate().rev() {
                let n = v.values.len();
                values[slot] = (v.key.clone(), v.values[rest % n].clone());
                rest /= n;
            }
            PlannedCase { index, id: format!("c{index:0width$}"), values }
        })
        .collect()
}

/// A `--shard i/N` selection: cases with index ≡ i (mod N). 0 ≤ i < N.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// This shard, 0-based.
    pub index: usize,
    /// Number of shards.
    pub count: usize,
}

impl Shard {
    /// The whole sweep.
    pub const ALL: Shard = Shard { index: 0, count: 1 };

    /// Parses `i/N`.
    pub fn parse(arg: &str) -> CaseResult<Shard> {
        let fail = || {
            CaseError::Usage(format!(
                "--shard {arg}: expected i/N with 0 ≤ i < N, e.g. --shard 0/4 (the first of four slices); \
                 in a Slurm array use --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT"
            ))
        };
        let (i, n) = arg.split_once('/').ok_or_else(fail)?;
        let (index, count): (usize, usize) =
            (i.trim().parse().map_err(|_| fail())?, n.trim().parse().map_err(|_| fail())?);
        if count == 0 || index >= count {
            return Err(fail());
        }
        Ok(Shard { index, count })
    }

    /// Whether this shard runs the case with this index. Interleaved, so every shard gets a
    /// similar mix of cheap and expensive cases.
    pub fn contains(&self, index: usize) -> bool {
        index % self.count == self.index
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_and_ranges_parse() {
        let v = parse_vary("operating.speed_rpm=600:1200:4").unwrap();
        assert_eq!(v.values, ["600.0", "800.0", "1000.0", "1200.0"]);
        let v = parse_vary("fault.0.fraction=0.1, 0.2,0.35").unwrap();
        assert_eq!(v.key, "fault.0.fraction");
        assert_eq!(v.values, ["0.1", "0.2", "0.35"]);
        let v = parse_vary("stiffness.model=rectangular,potential_energy").unwrap();
        assert_eq!(v.values.len(), 2);
    }

    #[test]
    fn bad_vary_options_say_what_to_write() {
        for (arg, msg) in [
            ("speed", "expected KEY=v1,v2"),
            ("a..b=1", "is not a key path"),
            ("a.b=1,,2", "an empty value"),
            ("a.b=1:x:3", "`x` in start:stop:count is not a number"),
            ("a.b=1:2:0", "a count ≥ 1"),
            ("a.b=1:2:1", "a count of 1 needs start = stop"),
        ] {
            let e = parse_vary(arg).unwrap_err().to_string();
            assert!(e.contains(msg), "{arg}: {e}");
        }
    }

    #[test]
    fn the_product_varies_the_first_key_slowest_and_ids_are_stable() {
        let a = Vary { key: "a.x".into(), values: vec!["1".into(), "2".into()] };
        let b = Vary { key: "b.y".into(), values: vec!["p".into(), "q".into(), "r".into()] };
        let cases = expand(&[a, b]);
        assert_eq!(cases.len(), 6);
        assert_eq!(cases[0].values, [("a.x".into(), "1".into()), ("b.y".into(), "p".into())]);
        assert_eq!(cases[2].values[1].1, "r");
        assert_eq!(cases[3].values[0].1, "2");
        assert_eq!(cases[5].id, "c000005");
        assert!(expand(&[]).len() == 1, "no --vary: the base case alone");
    }

    #[test]
    fn shards_partition_the_cases() {
        let n = 1000;
        let shards: Vec<Shard> = (0..7).map(|i| Shard::parse(&format!("{i}/7")).unwrap()).collect();
        for index in 0..n {
            assert_eq!(shards.iter().filter(|s| s.contains(index)).count(), 1);
        }
        assert!(Shard::parse("7/7").is_err() && Shard::parse("1/0").is_err() && Shard::parse("a/b").is_err());
    }
}
