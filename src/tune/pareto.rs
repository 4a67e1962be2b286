//! The non-dominated set of points of two metrics, both lower-is-better.

/// The items of `points` (`(id, [a, b])`) that no other dominates (is no
/// worse in both and better in one), in increasing `a`; of equal points
/// the first given is kept. NaN pairs are never on the front.
///
/// ```
/// use circumnav::tune::pareto::front;
/// let p = [(0, [1.0, 5.0]), (1, [2.0, 2.0]), (2, [3.0, 2.0]), (3, [4.0, 1.0]), (4, [2.0, 2.0])];
/// assert_eq!(front(&p), vec![0, 1, 3]);
/// ```
pub fn front(points: &[(usize, [f64; 2])]) -> Vec<usize> {
    let mut sorted: Vec<&(usize, [f64; 2])> = points
        .iter()
        .filter(|(_, [a, b])| !a.is_nan() && !b.is_nan())
        .collect();
    sorted.sort_by(|x, y| {
        x.1[0]
            .total_cmp(&y.1[0])
            .then(x.1[1].total_cmp(&y.1[1]))
            .then(x.0.cmp(&y.0))
    });
    let mut out = Vec::new();
    let mut lowest_b = f64::INFINITY;
    for (id, [_, b]) in sorted {
        if *b < lowest_b {
            lowest_b = *b;
            out.push(*id);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dominated_and_equal_points_are_left_out() {
        let p = [
            (7, [0.5, 9.0]),
            (3, [0.5, 8.0]),
            (1, [1.0, 1.0]),
            (2, [1.0, 1.0]),
            (4, [0.9, f64::NAN]),
        ];
        assert_eq!(front(&p), vec![3, 1]);
        assert!(front(&[]).is_empty());
    }
}
