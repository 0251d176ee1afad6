//! The one way a figure is made: drawn once as SVG (plotters' SVG backend), then rasterised to
//! an anti-aliased PNG at [`PNG_SCALE`] times the SVG's size and, if asked, converted to PDF,
//! each written atomically.
//!
//! The rasteriser is resvg: pure Rust (nothing to install on a fresh machine), anti-aliased
//! (tiny-skia), deterministic, and it takes the bundled font from memory, so no system font is
//! ever looked up. The PDF comes from svg2pdf (the Typst project's converter, on the same usvg
//! tree), which embeds the subset of the bundled font the labels use, so the text stays text. Every panel reports where its legend went and how many plotted points the
//! legend box covers ([`PanelLayout`]); a figure whose legend covers data is refused.

use super::style::{FONT, FONT_DATA, GREY, SUBTITLE_SIZE, UNIT, px, register_font};
use anyhow::Context;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

/// The PNG's pixels per SVG pixel.
pub const PNG_SCALE: u32 = 2;

pub type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;

/// Which files a figure is written as.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Formats {
    pub svg: bool,
    pub png: bool,
    pub pdf: bool,
}

impl Formats {
    /// The one format a path's extension names (`.svg`, `.png` or `.pdf`).
    pub fn from_extension(path: &Path) -> Result<Formats, String> {
        let none = Formats {
            svg: false,
            png: false,
            pdf: false,
        };
        match path.extension().and_then(|e| e.to_str()) {
            Some(e) if e.eq_ignore_ascii_case("svg") => Ok(Formats { svg: true, ..none }),
            Some(e) if e.eq_ignore_ascii_case("png") => Ok(Formats { png: true, ..none }),
            Some(e) if e.eq_ignore_ascii_case("pdf") => Ok(Formats { pdf: true, ..none }),
            _ => Err(format!(
                "`{}` must end in .svg, .png or .pdf (the picture's format)",
                path.display()
            )),
        }
    }
}

/// A rectangle in SVG units ([`UNIT`] per pixel), corners inclusive.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Rect {
    pub x0: i32,
    pub y0: i32,
    pub x1: i32,
    pub y1: i32,
}

impl Rect {
    pub fn contains(&self, (x, y): (i32, i32)) -> bool {
        (self.x0..=self.x1).contains(&x) && (self.y0..=self.y1).contains(&y)
    }
}

/// Where a panel's legend went, checked against everything the panel plots.
#[derive(Clone, Debug, serde::Serialize)]
pub struct PanelLayout {
    pub title: String,
    pub plot_area: Rect,
    pub legend: Option<Rect>,
    /// "inside upper right", "outside right", "below the map", ...
    pub legend_place: String,
    /// Pixels of every plotted line (sampled at 2 px or finer), marker and cell centre.
    #[serde(skip)]
    pub data: Vec<(i32, i32)>,
    pub data_pixels: usize,
    /// Plotted pixels inside the legend box: zero, or the figure is refused.
    pub covered: usize,
    /// Markers not drawn because they lie outside the plotted range.
    pub markers_outside: Vec<String>,
}

impl PanelLayout {
    pub fn new(
        title: &str,
        plot_area: Rect,
        legend: Option<Rect>,
        legend_place: &str,
        data: Vec<(i32, i32)>,
    ) -> Self {
        let covered = legend.map_or(0, |l| covered(&l, &data));
        PanelLayout {
            title: title.into(),
            plot_area,
            legend,
            legend_place: legend_place.into(),
            data_pixels: data.len(),
            data,
            covered,
            markers_outside: vec![],
        }
    }
}

/// How many of `data`'s pixels lie inside `legend`.
pub fn covered(legend: &Rect, data: &[(i32, i32)]) -> usize {
    data.iter().filter(|p| legend.contains(**p)).count()
}

/// What was written for one figure.
#[derive(Clone, Debug, serde::Serialize)]
pub struct FigureLayout {
    pub stem: String,
    pub svg_size: (u32, u32),
    /// Where a PNG was written.
    pub png_size: Option<(u32, u32)>,
    pub panels: Vec<PanelLayout>,
}

/// Draws a figure of `size` pixels (the SVG's width and height; its view box has [`UNIT`]
/// units per pixel): an optional subtitle (the inputs), then `draw` on the rest. Returns the
/// SVG document and the panels' layouts.
pub fn draw_svg(
    size: (u32, u32),
    subtitle: &str,
    draw: impl FnOnce(&Area) -> anyhow::Result<Vec<PanelLayout>>,
) -> anyhow::Result<(String, Vec<PanelLayout>)> {
    register_font();
    let mut svg = String::new();
    let panels = {
        let units = (size.0 * UNIT as u32, size.1 * UNIT as u32);
        let root = SVGBackend::with_string(&mut svg, units).into_drawing_area();
        root.fill(&WHITE)?;
        let body = if subtitle.is_empty() {
            root.clone()
        } else {
            let font = (FONT, SUBTITLE_SIZE).into_font().color(&GREY);
            let lines = wrap(
                &root,
                &super::style::math(subtitle),
                &font,
                px(size.0 as i32 - 24),
            );
            let line_height = (SUBTITLE_SIZE * 1.35) as i32;
            for (k, line) in lines.iter().enumerate() {
                root.draw(&Text::new(
                    line.as_str(),
                    (px(12), px(8) + k as i32 * line_height),
                    font.clone(),
                ))?;
            }
            root.split_vertically(px(12) + lines.len() as i32 * line_height)
                .1
        };
        let panels = draw(&body)?;
        root.present()?;
        panels
    };
    // the document's size in pixels, its drawing in units
    let (from, to) = (
        format!(
            r#"width="{}" height="{}""#,
            size.0 * UNIT as u32,
            size.1 * UNIT as u32
        ),
        format!(r#"width="{}" height="{}""#, size.0, size.1),
    );
    anyhow::ensure!(svg.contains(&from), "plotters' SVG header changed");
    let svg = svg.replacen(&from, &to, 1);
    for p in &panels {
        anyhow::ensure!(
            p.covered == 0,
            "the legend of panel `{}` covers {} plotted pixels",
            p.title,
            p.covered
        );
    }
    Ok((svg, panels))
}

/// The subtitle in lines no wider than `width`, broken after "; ".
fn wrap(area: &Area, text: &str, font: &TextStyle, width: i32) -> Vec<String> {
    let mut lines: Vec<String> = vec![];
    for part in text.split_inclusive("; ") {
        match lines.last_mut() {
            Some(line)
                if area
                    .estimate_text_size(&format!("{line}{part}"), font)
                    .is_ok_and(|(w, _)| w as i32 <= width) =>
            {
                line.push_str(part)
            }
            _ => lines.push(part.to_string()),
        }
    }
    lines.iter().map(|l| l.trim_end().to_string()).collect()
}

fn font_database() -> resvg::usvg::fontdb::Database {
    let mut db = resvg::usvg::fontdb::Database::new();
    db.load_font_data(FONT_DATA.to_vec());
    db.set_sans_serif_family(FONT);
    db
}

/// Parses an SVG document with the bundled font as the only one.
pub fn parse_svg(svg: &str) -> anyhow::Result<resvg::usvg::Tree> {
    let options = resvg::usvg::Options {
        font_family: FONT.into(),
        fontdb: std::sync::Arc::new(font_database()),
        ..Default::default()
    };
    resvg::usvg::Tree::from_str(svg, &options).context("the SVG does not parse")
}

/// The SVG rasterised at `scale`, on white, as PNG bytes.
pub fn rasterise(svg: &str, scale: u32) -> anyhow::Result<Vec<u8>> {
    let tree = parse_svg(svg)?;
    let size = tree.size().to_int_size();
    let mut pixmap = resvg::tiny_skia::Pixmap::new(size.width() * scale, size.height() * scale)
        .context("the PNG's size is zero or too large")?;
    pixmap.fill(resvg::tiny_skia::Color::WHITE);
    resvg::render(
        &tree,
        resvg::tiny_skia::Transform::from_scale(scale as f32, scale as f32),
        &mut pixmap.as_mut(),
    );
    pixmap.encode_png().context("PNG encoding failed")
}

/// The SVG as PDF, its text in the embedded subset of the bundled font; a pixel is a CSS
/// pixel (1/96 in), as in the SVG.
pub fn to_pdf(svg: &str) -> anyhow::Result<Vec<u8>> {
    svg2pdf::to_pdf(
        &parse_svg(svg)?,
        svg2pdf::ConversionOptions::default(),
        svg2pdf::PageOptions { dpi: 96.0 },
    )
    .map_err(|e| anyhow::anyhow!("PDF conversion failed: {e}"))
}

/// Writes the figure as `<stem>.svg`, `.png` and/or `.pdf` (each atomically; no file is
/// touched unless the drawing, rasterising and converting succeeded).
pub fn write_figure(
    stem: &Path,
    formats: Formats,
    size: (u32, u32),
    subtitle: &str,
    draw: impl FnOnce(&Area) -> anyhow::Result<Vec<PanelLayout>>,
) -> anyhow::Result<(Vec<PathBuf>, FigureLayout)> {
    let (svg, panels) = draw_svg(size, subtitle, draw)?;
    let png = if formats.png {
        Some(rasterise(&svg, PNG_SCALE)?)
    } else {
        None
    };
    let pdf = if formats.pdf {
        Some(to_pdf(&svg)?)
    } else {
        None
    };
    let mut files = vec![];
    if formats.svg {
        let path = stem.with_extension("svg");
        crate::output::files::write_atomic(&path, svg.as_bytes())?;
        files.push(path);
    }
    for (bytes, extension) in [(png, "png"), (pdf, "pdf")] {
        if let Some(bytes) = bytes {
            let path = stem.with_extension(extension);
            crate::output::files::write_atomic(&path, &bytes)?;
            files.push(path);
        }
    }
    let layout = FigureLayout {
        stem: stem
            .file_name()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default(),
        svg_size: size,
        png_size: formats
            .png
            .then_some((size.0 * PNG_SCALE, size.1 * PNG_SCALE)),
        panels,
    };
    Ok((files, layout))
}

/// A single picture at `path`, its format from the extension (`simulate --plot`, `map --out`).
pub fn write_picture(
    path: &Path,
    size: (u32, u32),
    subtitle: &str,
    draw: impl FnOnce(&Area) -> anyhow::Result<Vec<PanelLayout>>,
) -> anyhow::Result<FigureLayout> {
    let formats = Formats::from_extension(path).map_err(anyhow::Error::msg)?;
    Ok(write_figure(path, formats, size, subtitle, draw)?.1)
}

/// Everything `twistcar figures` writes, in order, with each figure's layout.
pub struct Output {
    pub dir: PathBuf,
    pub formats: Formats,
    pub files: Vec<PathBuf>,
    pub figures: Vec<FigureLayout>,
}

impl Output {
    pub fn new(dir: &Path, formats: Formats) -> Self {
        Output {
            dir: dir.to_path_buf(),
            formats,
            files: vec![],
            figures: vec![],
        }
    }

    /// A data or report file beside the figures.
    pub fn text(&mut self, name: &str, contents: &str) -> anyhow::Result<()> {
        let path = self.dir.join(name);
        crate::output::files::write_atomic(&path, contents.as_bytes())?;
        self.files.push(path);
        Ok(())
    }

    /// A CSV beside the figures by `table`, with its sidecar `<stem>.json`: the inputs and each
    /// column's unit.
    pub fn table<'r, R: 'r>(
        &mut self,
        name: &str,
        table: &crate::csv::Table<R>,
        rows: impl IntoIterator<Item = &'r R>,
        inputs: serde_json::Value,
    ) -> anyhow::Result<()> {
        use crate::output::files::{Header, sidecar_path, write_table};
        let path = self.dir.join(name);
        write_table(&path, table, rows, Header::Written, inputs)?;
        self.files.push(sidecar_path(&path));
        self.files.push(path);
        Ok(())
    }

    /// A result as JSON beside the figures.
    pub fn json(&mut self, name: &str, result: &impl serde::Serialize) -> anyhow::Result<()> {
        self.text(name, &crate::output::json(result)?)
    }

    pub fn figure(
        &mut self,
        stem: &str,
        size: (u32, u32),
        subtitle: &str,
        draw: impl FnOnce(&Area) -> anyhow::Result<Vec<PanelLayout>>,
    ) -> anyhow::Result<()> {
        let (files, layout) =
            write_figure(&self.dir.join(stem), self.formats, size, subtitle, draw)?;
        self.files.extend(files);
        self.figures.push(layout);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_legend_over_a_plotted_pixel_counts_it() {
        let legend = Rect {
            x0: 10,
            y0: 10,
            x1: 20,
            y1: 20,
        };
        assert_eq!(covered(&legend, &[(5, 5), (10, 15), (20, 20), (21, 15)]), 2);
        let layout = PanelLayout::new("p", legend, Some(legend), "inside", vec![(15, 15)]);
        assert_eq!(layout.covered, 1);
        let refused = draw_svg((100, 100), "", |_| Ok(vec![layout]));
        assert!(refused.unwrap_err().to_string().contains("covers 1"));
    }

    #[test]
    fn the_extension_names_the_format() {
        assert_eq!(
            Formats::from_extension(Path::new("a.SVG")),
            Ok(Formats {
                svg: true,
                png: false,
                pdf: false
            })
        );
        assert!(Formats::from_extension(Path::new("a.pdf")).unwrap().pdf);
        assert!(Formats::from_extension(Path::new("a.jpg")).is_err());
    }
}
