//! Text reports for the terminal: a plain table of name, unit and values, and the geometry
//! table of `geardyn geometry`. (The JSON reports live in `geardyn_case`.)

pub mod compare;

use geardyn_case::GeometryReport;

/// The geometry report as a readable table in engineering units.
pub fn geometry_text(r: &GeometryReport) -> String {
    let mut t = Table::default();
    t.header("", "pinion", "gear");
    t.pair_row("teeth", "", [f64::from(r.teeth[0]), f64::from(r.teeth[1])], 0);
    t.pair_row("pitch radius r", "mm", r.pitch_radius_m.map(|v| v * 1e3), 3);
    t.pair_row("base radius rb", "mm", r.base_radius_m.map(|v| v * 1e3), 3);
    t.pair_row("tip radius ra", "mm", r.tip_radius_m.map(|v| v * 1e3), 3);
    t.pair_row("root radius rf", "mm", r.root_radius_m.map(|v| v * 1e3), 3);
    t.pair_row("tip thickness", "mm", r.tip_thickness_m.map(|v| v * 1e3), 3);
    t.pair_row("mass", "kg", r.mass_kg, 4);
    t.pair_row("polar inertia J", "kg m²", r.inertia_kgm2, 8);
    t.blank();
    t.row("module m", "mm", r.module_m * 1e3, 3);
    t.row("gear ratio i", "", r.gear_ratio, 4);
    t.row("centre distance a_w", "mm", r.center_distance_m * 1e3, 4);
    t.row("working pressure angle", "°", r.working_pressure_angle_deg, 4);
    t.row("contact ratio ε_α", "", r.contact_ratio, 4);
    t.row("base pitch p_b", "mm", r.base_pitch_m * 1e3, 4);
    t.row("line of action T1T2", "mm", r.line_of_action_m * 1e3, 4);
    let p = &r.path_of_contact_m;
    t.row("start of contact s_A", "mm", p.start * 1e3, 4);
    t.row("single contact from s_B", "mm", p.single_start * 1e3, 4);
    t.row("pitch point s_P", "mm", p.pitch * 1e3, 4);
    t.row("single contact to s_D", "mm", p.single_end * 1e3, 4);
    t.row("end of contact s_E", "mm", p.end * 1e3, 4);
    t.row("reduced mass m_e", "kg", r.reduced_mass_kg, 5);
    t.row("pinion speed", "rpm", r.pinion_speed_rpm, 1);
    t.row("mesh frequency f_m", "Hz", r.mesh_frequency_hz, 3);
    t.row("mesh period T_m", "ms", r.mesh_period_s * 1e3, 5);
    let mut out = t.finish();
    for w in &r.warnings {
        out.push_str(&format!("warning: {w}\n"));
    }
    out
}

/// A plain text table of name, unit and one or two values.
#[derive(Default)]
pub struct Table {
    out: String,
}

impl Table {
    /// Column titles.
    pub fn header(&mut self, name: &str, a: &str, b: &str) {
        self.out.push_str(&format!("{name:<28} {:<7} {a:>14} {b:>14}\n", ""));
    }

    /// A quantity with a value per wheel.
    pub fn pair_row(&mut self, name: &str, unit: &str, v: [f64; 2], digits: usize) {
        self.out.push_str(&format!("{name:<28} {unit:<7} {:>14.digits$} {:>14.digits$}\n", v[0], v[1]));
    }

    /// A quantity of the pair.
    pub fn row(&mut self, name: &str, unit: &str, v: f64, digits: usize) {
        self.out.push_str(&format!("{name:<28} {unit:<7} {v:>14.digits$}\n"));
    }

    /// An empty line.
    pub fn blank(&mut self) {
        self.out.push('\n');
    }

    /// The table's text.
    pub fn finish(self) -> String {
        self.out
    }
}
