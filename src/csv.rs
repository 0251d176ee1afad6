//! CSV fields and rows as text, with no file behind them: the one number format of every CSV
//! (a utility below the pipeline's stages, like [`crate::parallel`]; writing files is
//! [`crate::output::files`]'s).

/// A value as a CSV field. Numbers take the shortest form that reads back to the same f64, with
/// an exponent where that is shorter (`1.949080997518634e-18`, not 35 decimals): Rust's `{:?}`.
pub trait CsvField {
    fn csv_field(&self) -> String;
}

impl CsvField for f64 {
    fn csv_field(&self) -> String {
        format!("{self:?}")
    }
}

macro_rules! displayed_field {
    ($($t:ty),*) => {
        $(impl CsvField for $t {
            fn csv_field(&self) -> String {
                self.to_string()
            }
        })*
    };
}
displayed_field!(u8, usize, i32, i64, bool, &str, String);

impl<T: CsvField> CsvField for Option<T> {
    /// None is an empty field.
    fn csv_field(&self) -> String {
        self.as_ref().map_or(String::new(), CsvField::csv_field)
    }
}

/// One column of a [`Table`]: its name, its unit (for the sidecar) and its field in a row.
pub struct Column<'a, R> {
    pub name: String,
    pub unit: String,
    field: Box<dyn Fn(&R) -> String + 'a>,
}

/// A column specification for rows of type `R`: the one source of a CSV's header, its rows and
/// its sidecar's units, so the three cannot disagree.
pub struct Table<'a, R> {
    columns: Vec<Column<'a, R>>,
}

impl<R> Default for Table<'_, R> {
    fn default() -> Self {
        Table { columns: vec![] }
    }
}

impl<'a, R> Table<'a, R> {
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a column whose field is `value(row)`.
    pub fn column<T: CsvField>(
        mut self,
        name: impl Into<String>,
        unit: impl Into<String>,
        value: impl Fn(&R) -> T + 'a,
    ) -> Self {
        self.push(name, unit, value);
        self
    }

    /// [`Self::column`] in place, for columns added in a loop.
    pub fn push<T: CsvField>(
        &mut self,
        name: impl Into<String>,
        unit: impl Into<String>,
        value: impl Fn(&R) -> T + 'a,
    ) {
        self.columns.push(Column {
            name: name.into(),
            unit: unit.into(),
            field: Box::new(move |r| value(r).csv_field()),
        });
    }

    pub fn columns(&self) -> &[Column<'a, R>] {
        &self.columns
    }

    pub fn into_columns(self) -> Vec<Column<'a, R>> {
        self.columns
    }

    /// Adds another table's column, reading its field from the part of `R` that `part` gives.
    pub fn push_field<S: 'a>(&mut self, column: Column<'a, S>, part: fn(&R) -> &S)
    where
        R: 'a,
    {
        let field = column.field;
        self.columns.push(Column {
            name: column.name,
            unit: column.unit,
            field: Box::new(move |r| field(part(r))),
        });
    }

    pub fn header(&self) -> String {
        let names: Vec<&str> = self.columns.iter().map(|c| c.name.as_str()).collect();
        names.join(",")
    }

    /// One line (without the newline).
    pub fn row(&self, row: &R) -> String {
        let fields: Vec<String> = self.columns.iter().map(|c| (c.field)(row)).collect();
        fields.join(",")
    }

    /// The rows, one line each, without the header (for shards that concatenate).
    pub fn body<'r>(&self, rows: impl IntoIterator<Item = &'r R>) -> String
    where
        R: 'r,
    {
        rows.into_iter().map(|r| self.row(r) + "\n").collect()
    }

    /// The header and the rows.
    pub fn csv<'r>(&self, rows: impl IntoIterator<Item = &'r R>) -> String
    where
        R: 'r,
    {
        format!("{}\n{}", self.header(), self.body(rows))
    }
}

/// The fields of one line written by [`Table::row`], the quotes of a [`quoted`] field removed
/// (a comma inside quotes stays in its field).
pub fn fields(line: &str) -> Vec<String> {
    let mut out = vec![String::new()];
    let mut inside = false;
    for c in line.chars() {
        match c {
            '"' => inside = !inside,
            ',' if !inside => out.push(String::new()),
            c => out.last_mut().expect("one field").push(c),
        }
    }
    out
}

/// A text field quoted for CSV (inner double quotes become single), empty if `None`.
pub fn quoted(text: Option<&str>) -> String {
    text.map(|t| format!("\"{}\"", t.replace('"', "'")))
        .unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_table_gives_header_rows_and_units_from_one_specification() {
        let t = Table::new()
            .column("x", "m", |r: &(f64, Option<usize>)| r.0)
            .column("n", "count", |r: &(f64, Option<usize>)| r.1);
        let rows = [(0.1, Some(3)), (1e-20, None)];
        assert_eq!(t.csv(&rows), "x,n\n0.1,3\n1e-20,\n");
        assert_eq!(t.body(&rows[1..]), "1e-20,\n");
        let units: Vec<(&str, &str)> = t
            .columns()
            .iter()
            .map(|c| (c.name.as_str(), c.unit.as_str()))
            .collect();
        assert_eq!(units, [("x", "m"), ("n", "count")]);
        assert_eq!(quoted(Some("a \"b\", c")), "\"a 'b', c\"");
    }
}
