//! `meniscus plot FILE --x COL --y COL[,COL...] -o out.png`: line plots of the time series
//! that `fix print` and `fix ave/time` write.

use meniscus_io::{read_columns, save_plot, PlotOptions, Series};
use std::path::PathBuf;

/// Arguments of `meniscus plot`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Column file: whitespace-separated numbers, `#` comment lines (the last one before
    /// the data may name the columns).
    file: PathBuf,
    /// Abscissa: a column name or a 1-based column number.
    #[arg(long, default_value = "1")]
    x: String,
    /// Ordinates: column names or numbers, comma-separated.
    #[arg(long, default_value = "2")]
    y: String,
    /// Output PNG.
    #[arg(short, long)]
    output: PathBuf,
    /// Title (default: the file name).
    #[arg(long)]
    title: Option<String>,
    /// Abscissa label with its unit (default: the column name).
    #[arg(long)]
    xlabel: Option<String>,
    /// Ordinate label with its unit (default: the column names).
    #[arg(long)]
    ylabel: Option<String>,
    /// Legend names for the ordinates, comma-separated (default: the column names); those
    /// of the `--also` files follow.
    #[arg(long)]
    labels: Option<String>,
    /// Another column file whose first two columns are one more series (data at other
    /// abscissae, such as measurements); repeatable.
    #[arg(long)]
    also: Vec<PathBuf>,
}

/// A column by name or 1-based number: (name, values).
fn column(
    t: &meniscus_io::ColumnTable,
    key: &str,
    file: &str,
) -> Result<(String, Vec<f64>), String> {
    if let Some(v) = t.column(key) {
        return Ok((key.to_string(), v.to_vec()));
    }
    match key.parse::<usize>() {
        Ok(k) if k >= 1 && k <= t.columns.len() => {
            Ok((t.names[k - 1].clone(), t.columns[k - 1].clone()))
        }
        _ => Err(format!(
            "{file}: no column '{key}' (columns: {}; or a number 1..={})",
            t.names.join(" "),
            t.columns.len()
        )),
    }
}

pub fn run(a: Args) -> Result<(), String> {
    let file = a.file.display().to_string();
    let t = read_columns(&a.file).map_err(|e| e.to_string())?;
    if t.rows() == 0 {
        return Err(format!("{file}: no data rows"));
    }
    let (xname, x) = column(&t, &a.x, &file)?;
    let ys: Vec<(String, Vec<f64>)> =
        a.y.split(',')
            .map(|k| column(&t, k.trim(), &file))
            .collect::<Result<_, _>>()?;
    let labels: Vec<String> = match &a.labels {
        Some(l) => l.split(',').map(|s| s.trim().to_string()).collect(),
        None => ys.iter().map(|(n, _)| n.clone()).collect(),
    };
    let mut ys = ys;
    let mut xs = vec![x; ys.len()];
    for f in &a.also {
        let name = f.display().to_string();
        let t = read_columns(f).map_err(|e| e.to_string())?;
        let (_, ax) = column(&t, "1", &name)?;
        let (an, ay) = column(&t, "2", &name)?;
        xs.push(ax);
        ys.push((an, ay));
    }
    let series: Vec<Series> = ys
        .iter()
        .enumerate()
        .map(|(k, (_, y))| Series {
            label: labels.get(k).map(|s| s.as_str()).unwrap_or(""),
            x: &xs[k],
            y,
            color: None,
        })
        .collect();
    let opts = PlotOptions {
        title: a.title.unwrap_or_else(|| {
            a.file
                .file_name()
                .map(|f| f.to_string_lossy().to_string())
                .unwrap_or_default()
        }),
        xlabel: a.xlabel.unwrap_or(xname),
        ylabel: a.ylabel.unwrap_or_else(|| {
            ys.iter()
                .map(|(n, _)| n.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        }),
        ..PlotOptions::default()
    };
    save_plot(&a.output, &series, &opts).map_err(|e| e.to_string())?;
    println!("{}: {} of {} rows", a.output.display(), ys.len(), t.rows());
    Ok(())
}
