//! Matrix expansion: named cases (outermost) x cartesian product axes (first axis slowest) x
//! zipped rows (innermost). Deterministic: only Vecs, in file order. Stable case ids.
use super::model::Value;

/// One assignment of the matrix, still by name (validated later); `V` is the value (with what
/// the caller keeps of it, e.g. its place in the file).
pub type Row<V = Value> = Vec<(String, V)>;

/// Cartesian product of `axes`, the first axis varying slowest.
pub fn product<V: Clone>(axes: &[(String, Vec<V>)]) -> Vec<Row<V>> {
    let mut rows: Vec<Row<V>> = vec![Vec::new()];
    for (name, values) in axes {
        let mut next = Vec::with_capacity(rows.len() * values.len());
        for r in &rows {
            for v in values {
                let mut r2 = r.clone();
                r2.push((name.clone(), v.clone()));
                next.push(r2);
            }
        }
        rows = next;
    }
    rows
}

/// Rows of equal-length axes taken together; `None` if the lengths differ.
pub fn zip<V: Clone>(axes: &[(String, Vec<V>)]) -> Option<Vec<Row<V>>> {
    let Some(n) = axes.first().map(|a| a.1.len()) else {
        return Some(vec![Vec::new()]);
    };
    if axes.iter().any(|a| a.1.len() != n) {
        return None;
    }
    Some((0..n).map(|i| axes.iter().map(|(k, v)| (k.clone(), v[i].clone())).collect()).collect())
}

/// FNV-1a, 64 bit, from the usual offset basis: a stable hash that does not depend on the
/// platform or the Rust version (the fmi2 crate's, which also makes the FMU's GUID).
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    fmi2::fnv1a64(fmi2::FNV_OFFSET_BASIS, bytes)
}

/// Canonical text of an assignment: sorted by name, typed values.
pub fn canonical(assignment: &[(String, Value)]) -> String {
    let mut a: Vec<&(String, Value)> = assignment.iter().collect();
    a.sort_by(|x, y| x.0.cmp(&y.0));
    let mut s = String::new();
    for (k, v) in a {
        let t = match v {
            Value::Bool(_) => "b",
            Value::Int(_) => "i",
            Value::Real(_) => "r",
            Value::Str(_) => "s",
        };
        s.push_str(&format!("{k}={t}:{v}\n"));
    }
    s
}

/// `c0007-1a2b3c4d`: expansion index and a hash of the case's name and resolved assignment.
pub fn case_id(index: usize, name: Option<&str>, assignment: &[(String, Value)]) -> String {
    let text = format!("{}\n{}", name.unwrap_or(""), canonical(assignment));
    format!("c{index:04}-{:08x}", (fnv1a64(text.as_bytes()) >> 32) as u32)
}

#[cfg(test)]
mod tests {
    use super::*;
    fn ax(n: &str, v: &[i64]) -> (String, Vec<Value>) {
        (n.into(), v.iter().map(|&i| Value::Int(i)).collect())
    }
    #[test]
    fn product_order_first_axis_slowest() {
        let rows = product(&[ax("a", &[1, 2]), ax("b", &[3, 4, 5])]);
        assert_eq!(rows.len(), 6);
        assert_eq!(rows[1], vec![("a".into(), Value::Int(1)), ("b".into(), Value::Int(4))]);
        assert_eq!(rows[3][0].1, Value::Int(2));
    }
    #[test]
    fn zip_needs_equal_lengths() {
        assert_eq!(zip(&[ax("a", &[1, 2]), ax("b", &[3, 4])]).unwrap().len(), 2);
        assert!(zip(&[ax("a", &[1, 2]), ax("b", &[3])]).is_none());
    }
    #[test]
    fn ids_are_stable_and_order_free() {
        let a = vec![("x".to_string(), Value::Real(1.5)), ("n".to_string(), Value::Int(2))];
        let b = vec![("n".to_string(), Value::Int(2)), ("x".to_string(), Value::Real(1.5))];
        assert_eq!(case_id(3, None, &a), case_id(3, None, &b));
        assert_ne!(case_id(3, None, &a), case_id(3, Some("named"), &a));
        // Pinned: any change to the id scheme shows up here.
        assert_eq!(fnv1a64(b"a"), 0xaf63dc4c8601ec8c);
    }
}
