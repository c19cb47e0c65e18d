//! Frame columns written with field names, as the attribute and the messages write them.

use liestab_core::FrameColumn;

/// The display name of a column, e.g. `[[drive, steer], drive]`.
pub fn column_name(kind: FrameColumn, fields: &[String]) -> String {
    let names: Vec<&str> = fields.iter().map(String::as_str).collect();
    kind.named(&names).to_string()
}

/// `frame = [a, b, [a, b]]`, the line that writes `kinds` in the attribute.
pub fn frame_line(kinds: &[FrameColumn], names: &[String]) -> String {
    let cols: Vec<String> = kinds.iter().map(|&k| column_name(k, names)).collect();
    format!("frame = [{}]", cols.join(", "))
}
