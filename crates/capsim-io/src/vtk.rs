//! ParaView output (used by the CLI and the Python module): a polygon mesh (the revolved
//! meridian, the 3D surface) as VTK XML PolyData (`.vtp`,
//! ASCII, 64-bit floats and offsets), the format of VTK's `vtkXMLPolyDataReader`
//! (<https://docs.vtk.org/en/latest/design_documents/VTKFileFormats.html>).

use capsim_core::mesh::PolygonMesh;
use std::fmt::Write;

/// The `.pvd` text of a time series: a VTK collection listing each `(time, file)` (files
/// relative to the `.pvd`), which ParaView opens as one animated data set.
pub fn collection(frames: &[(f64, String)]) -> String {
    let mut s = String::from(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" \
         byte_order=\"LittleEndian\">\n<Collection>\n",
    );
    for (t, file) in frames {
        let _ = writeln!(
            s,
            "<DataSet timestep=\"{t:?}\" group=\"\" part=\"0\" file=\"{file}\"/>"
        );
    }
    s.push_str("</Collection>\n</VTKFile>\n");
    s
}

/// The `.vtp` text of a surface: points, polygons and the named point fields.
pub fn polydata(surface: &PolygonMesh) -> String {
    let mut s = String::new();
    let (np, nf) = (surface.points.len(), surface.faces.len());
    s.push_str("<?xml version=\"1.0\"?>\n");
    s.push_str(
        "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" \
         header_type=\"UInt64\">\n<PolyData>\n",
    );
    let _ = writeln!(s, "<Piece NumberOfPoints=\"{np}\" NumberOfPolys=\"{nf}\">");
    s.push_str("<PointData>\n");
    for (name, values) in &surface.fields {
        array(&mut s, name, 1, values.iter().copied());
    }
    s.push_str("</PointData>\n<Points>\n");
    array(
        &mut s,
        "Points",
        3,
        surface.points.iter().flat_map(|p| p.iter().copied()),
    );
    s.push_str("</Points>\n<Polys>\n");
    let connectivity = surface.faces.iter().flatten().map(|&i| i as i64);
    integers(&mut s, "connectivity", connectivity);
    let offsets = surface.faces.iter().scan(0i64, |end, f| {
        *end += f.len() as i64;
        Some(*end)
    });
    integers(&mut s, "offsets", offsets);
    s.push_str("</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n");
    s
}

/// A Float64 DataArray (shortest round-trip decimal form of every value).
fn array(s: &mut String, name: &str, components: usize, values: impl Iterator<Item = f64>) {
    let _ = writeln!(
        s,
        "<DataArray type=\"Float64\" Name=\"{name}\" NumberOfComponents=\"{components}\" \
         format=\"ascii\">"
    );
    for v in values {
        let _ = write!(s, "{v:?} ");
    }
    s.push_str("\n</DataArray>\n");
}

/// An Int64 DataArray.
fn integers(s: &mut String, name: &str, values: impl Iterator<Item = i64>) {
    let _ = writeln!(
        s,
        "<DataArray type=\"Int64\" Name=\"{name}\" format=\"ascii\">"
    );
    for v in values {
        let _ = write!(s, "{v} ");
    }
    s.push_str("\n</DataArray>\n");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_triangle_has_its_points_polygon_and_field() {
        let surface = PolygonMesh {
            points: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
            faces: vec![vec![0, 1, 2]],
            fields: vec![("q_n", vec![0.5, -1.0, 1e-300])],
        };
        let text = polydata(&surface);
        assert!(text.contains("NumberOfPoints=\"3\" NumberOfPolys=\"1\""));
        assert!(text.contains("Name=\"q_n\""));
        assert!(text.contains("0.5 -1.0 1e-300 "));
        assert!(text.contains("0.0 0.0 0.0 1.0 0.0 0.0 0.0 1.0 0.0 "));
        assert!(text.contains("\n0 1 2 \n"));
        assert!(text.contains("\n3 \n"));
    }
}
