//! CSV fields and rows as text, with no file behind them: the one number format of every CSV
//! (a utility below the pipeline's stages, like [`crate::parallel`]; writing files is
//! [`crate::io`]'s).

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
displayed_field!(u8, usize, i32, i64, bool, &str, String, crate::params::Phi0);

impl<T: CsvField> CsvField for Option<T> {
    /// None is an empty field.
    fn csv_field(&self) -> String {
        self.as_ref().map_or(String::new(), CsvField::csv_field)
    }
}

/// One CSV line (without the newline) of the given fields.
#[macro_export]
macro_rules! csv_row {
    ($($field:expr),* $(,)?) => {
        [$($crate::csv::CsvField::csv_field(&$field)),*].join(",")
    };
}
