//! Where a diagram's labels go: each near the point it names, none over another, and those
//! that find no free place left out, rather than printed over each other (`fro4t`). Cells
//! are character cells in the terminal and character-sized boxes in an SVG figure.

/// A label to place: its width in cells and the cell of the point it names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LabelRequest {
    /// The text's width in cells.
    pub width: i32,
    /// The cell (column, row) of the point it names.
    pub anchor: (i32, i32),
}

/// A label's place: the cell its first character takes.
pub type Placed = Option<(i32, i32)>;

/// Place the labels of `requests`, the most important first, in an area of `columns` ×
/// `rows` cells. Each takes the first of its candidate places that lies wholly inside
/// the area and overlaps no label placed before it (nor touches one: a blank cell stays
/// between two), and of those, first, one close by (a label's width along its row, a
/// row up or down) whose cells are not `inked` (drawn on by a ray or a curve), so that
/// a label does not run into a line; a label with no such place is left out (None).
///
/// Candidates, in order: on the point, ending just before it, centred over it, just past
/// it, further before it; in its row, then one and two rows above and below; last, the
/// point's own place pushed inside the area.
pub fn place(
    requests: &[LabelRequest],
    columns: i32,
    rows: i32,
    inked: impl Fn(i32, i32) -> bool,
) -> Vec<Placed> {
    let mut taken: Vec<(i32, i32, i32)> = Vec::new();
    requests
        .iter()
        .map(|request| {
            let width = request.width.max(1);
            let (x, y) = request.anchor;
            let near = [0, -1, 1, -2, 2].into_iter().flat_map(|dy| {
                [0, -width - 1, -width / 2, width + 1, -2 * (width + 1)]
                    .into_iter()
                    .map(move |dx| (x + dx, y + dy))
            });
            let inside = (
                x.clamp(0, (columns - width).max(0)),
                y.clamp(0, (rows - 1).max(0)),
            );
            let candidates = near.chain([inside]);
            let free = |&(cx, cy): &(i32, i32)| {
                cx >= 0
                    && cy >= 0
                    && cx + width <= columns
                    && cy < rows
                    // A blank cell at least between two labels of one row.
                    && taken
                        .iter()
                        .all(|&(tx, ty, tw)| ty != cy || cx + width < tx || tx + tw < cx)
            };
            // Off the lines only close by: a label far from its point names nothing.
            let close = |&(cx, cy): &(i32, i32)| (cx - x).abs() <= width + 1 && (cy - y).abs() <= 1;
            let blank = |&(cx, cy): &(i32, i32)| (cx..cx + width).all(|c| !inked(c, cy));
            let spot = (candidates.clone())
                .find(|c| close(c) && free(c) && blank(c))
                .or_else(|| candidates.clone().find(free))?;
            taken.push((spot.0, spot.1, width));
            Some(spot)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn request(width: i32, x: i32, y: i32) -> LabelRequest {
        LabelRequest {
            width,
            anchor: (x, y),
        }
    }

    /// The cells a placed label takes.
    fn cells(request: &LabelRequest, at: (i32, i32)) -> Vec<(i32, i32)> {
        (0..request.width).map(|i| (at.0 + i, at.1)).collect()
    }

    #[test]
    fn labels_on_one_point_spread_out_and_never_overlap() {
        // Five rays leaving one hit point, and a sixth label that cannot fit anywhere.
        let requests: Vec<LabelRequest> = (0..5).map(|_| request(4, 10, 5)).collect();
        let placed = place(&requests, 30, 10, |_, _| false);
        let mut seen = std::collections::HashSet::new();
        for (request, at) in requests.iter().zip(&placed) {
            let at = at.expect("room for five");
            for cell in cells(request, at) {
                assert!(seen.insert(cell), "{cell:?} taken twice: {placed:?}");
                assert!((0..30).contains(&cell.0) && (0..10).contains(&cell.1));
            }
        }
        assert_eq!(placed[0], Some((10, 5)), "the first is on its point");
        assert_eq!(placed[1], Some((5, 5)), "the second ends a cell before it");
    }

    #[test]
    fn a_label_with_no_free_place_is_left_out() {
        // A one-row area with its middle taken: the second label has nowhere to go.
        let placed = place(&[request(6, 3, 0), request(6, 5, 0)], 10, 1, |_, _| false);
        assert_eq!(placed, [Some((3, 0)), None]);
        // Two short ones fit side by side, a blank cell apart.
        let placed = place(&[request(4, 0, 0), request(4, 0, 0)], 9, 1, |_, _| false);
        assert_eq!(placed, [Some((0, 0)), Some((5, 0))]);
        // And one wider than the area is left out rather than cut.
        assert_eq!(place(&[request(12, 0, 0)], 10, 3, |_, _| false), [None]);
    }

    #[test]
    fn a_label_moves_off_a_drawn_line_where_it_can() {
        // A line along row 5 from column 8: the label goes on the row above its point.
        let line = |x: i32, y: i32| y == 5 && x >= 8;
        assert_eq!(place(&[request(3, 10, 5)], 30, 10, line), [Some((10, 4))]);
        // A line from column 12 on: the label ends just before it.
        let right = |x: i32, y: i32| y == 5 && x >= 12;
        assert_eq!(place(&[request(3, 10, 5)], 30, 10, right), [Some((6, 5))]);
        // Lines in rows 4 to 6: the label goes on its point, not far off.
        let band = |_: i32, y: i32| (4..=6).contains(&y);
        assert_eq!(place(&[request(3, 10, 5)], 30, 10, band), [Some((10, 5))]);
        // Drawn everywhere: it still goes on its point rather than nowhere.
        assert_eq!(
            place(&[request(3, 10, 5)], 30, 10, |_, _| true),
            [Some((10, 5))]
        );
    }

    #[test]
    fn labels_stay_inside_the_area() {
        let placed = place(&[request(5, 28, 0), request(5, -3, 9)], 30, 10, |_, _| {
            false
        });
        assert_eq!(placed, [Some((22, 0)), Some((3, 9))]);
    }
}
