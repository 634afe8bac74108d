//! The state as a URL hash: a shared link restores the view exactly.
//!
//! ```text
//! #c=5f1e07a2&v=2&model=littlera&q=0,30,-45,20,0&qd=...&qdd=...&joint=4&step=8
//!   &view=frames,labels,dh&units=si&cam=-62,22,450,120,0,60&lang=zh-CN&theme=dark
//!   &target=axis,280,0,70,0,90,0&tip=0,0,-1.5,0,0,0&motion=quintic,2,0.5,0,0,0,0,0,0,60,-90,30,0
//! #exercise=v1.eyJ0aXRsZSI6...   (an instructor's exercise link: its arm and state
//!                                 are the exercise's, read by the extra package)
//! #c=...&v=2&m=<the model's JSON, deflate-raw, base64url>&q=...   (an edited model)
//! ```
//!
//! - Joint values are written as the page shows them, degrees for revolute joints
//!   and millimetres for prismatic ones (rates per second, accelerations per
//!   second squared); the camera as yaw and pitch in degrees, distance and target
//!   in mm; the target as its mode (`pose`, `axis`, `position`), the point in mm
//!   and roll, pitch, yaw in degrees; `tip` in N and N m; the motion as its kind,
//!   duration and time (s) and its ends' joint values (`super::motion`). `step`
//!   and `joint` count from 1, as the page does.
//! - An edited model travels packed (`m=`): its JSON compressed with the browser's
//!   `CompressionStream("deflate-raw")` and written in base64url (RFC 4648 section 5),
//!   a few hundred bytes where the percent-encoded JSON took kilobytes. Packing
//!   and unpacking are the browser's (`web/ui/link.js`); [`link_model`] says what
//!   model a link names, so the page can unpack and load it before the rest is read.
//! - `c=` comes first: a check (FNV-1a, 32 bits) of everything after it. A link cut
//!   short or changed by hand no longer matches, and the page says so.
//! - Reading is strict per field and forgiving per link: each field is read
//!   whole or not at all, and every field left out is named in the answer's
//!   `problems`, so nothing is half-applied silently. A link whose model cannot be
//!   read is not applied at all (its joint values would belong to another arm).
//! - Links of the first form (no `v=`: `step` from 0, `json=` with the model's
//!   percent-encoded JSON) are still read.
//!
//! A new section of the state is one more entry of [`FIELDS`].

use super::{
    from_display, numbers, to_display, IkGoal, Lang, MeshView, PageState, Theme, Toggles, Units,
};
use crate::ik::TargetMode;
use crate::model::{presets, JointType, Model};

/// The link format this module writes.
pub const VERSION: u32 = 2;

/// One field of a link: its key, how it is written, how it is read.
pub struct Field {
    /// The key, `q` in `q=0,30,-45`.
    pub key: &'static str,
    /// The value's text, or `None` to leave the field out.
    write: fn(&PageState, &Model) -> Option<String>,
    /// Reads the value into the state, whole or not at all.
    read: fn(&str, &Model, &mut PageState, Form) -> Result<(), String>,
}

/// Which form of link is read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Form {
    /// The first form: `step` from 0.
    First,
    /// This module's.
    Current,
}

/// The fields of a link after the model, in the order they are written.
pub const FIELDS: &[Field] = &[
    Field {
        key: "q",
        write: |s, m| Some(joint_list(&s.q, m)),
        read: |t, m, s, _| read_joints("q", t, m).map(|v| s.q = v),
    },
    Field {
        key: "qd",
        write: |s, m| Some(joint_list(&s.qd, m)),
        read: |t, m, s, _| read_joints("qd", t, m).map(|v| s.qd = v),
    },
    Field {
        key: "qdd",
        write: |s, m| Some(joint_list(&s.qdd, m)),
        read: |t, m, s, _| read_joints("qdd", t, m).map(|v| s.qdd = v),
    },
    Field {
        key: "tip",
        write: |s, _| s.tip.iter().any(|&x| x != 0.0).then(|| list(s.tip)),
        read: |t, _, s, _| {
            fixed::<6>(t, "6 numbers: fx, fy, fz (N), mx, my, mz (N m)").map(|v| s.tip = v)
        },
    },
    Field {
        key: "joint",
        write: |s, _| Some(s.joint.to_string()),
        read: |t, m, s, _| {
            let n = m.dof();
            match t.parse::<usize>() {
                Ok(j) if j <= n => {
                    s.joint = j;
                    Ok(())
                }
                _ => Err(format!("expected 0 (none) to {n}")),
            }
        },
    },
    Field {
        key: "step",
        write: |s, _| Some(s.step.to_string()),
        read: |t, m, s, form| {
            let last = 2 * m.dof();
            let first = usize::from(form == Form::First);
            match t.parse::<usize>() {
                Ok(k) if (1 - first..=last - first).contains(&k) => {
                    s.step = k + first;
                    Ok(())
                }
                _ => Err(format!("expected 1 to {last}")),
            }
        },
    },
    Field {
        key: "view",
        write: |s, _| Some(s.view.names().join(",")),
        read: |t, _, s, _| {
            let mut on = Toggles::NONE;
            for name in t.split(',').filter(|x| !x.is_empty()) {
                if !on.set(name, true) {
                    return Err(format!(
                        "unknown toggle {name:?} (known: {})",
                        Toggles::NAMES.join(", ")
                    ));
                }
            }
            s.view = on;
            Ok(())
        },
    },
    Field {
        key: "units",
        write: |s, _| (s.units == Units::Si).then(|| "si".into()),
        read: |t, _, s, _| match t {
            "si" => {
                s.units = Units::Si;
                Ok(())
            }
            "mm" => {
                s.units = Units::MmDeg;
                Ok(())
            }
            _ => Err("expected si or mm".into()),
        },
    },
    Field {
        key: "cam",
        write: |s, _| {
            s.camera.map(|c| {
                list([
                    c[0].to_degrees(),
                    c[1].to_degrees(),
                    c[2] * 1e3,
                    c[3] * 1e3,
                    c[4] * 1e3,
                    c[5] * 1e3,
                ])
            })
        },
        read: |t, _, s, _| {
            let v = fixed::<6>(t, "yaw, pitch (deg), distance > 0, target x, y, z (mm)")?;
            if v[2] <= 0.0 {
                return Err("the distance must be > 0".into());
            }
            s.camera = Some([
                v[0].to_radians(),
                v[1].to_radians(),
                v[2] / 1e3,
                v[3] / 1e3,
                v[4] / 1e3,
                v[5] / 1e3,
            ]);
            Ok(())
        },
    },
    Field {
        key: "lang",
        write: |s, _| s.lang.map(|l| l.tag().into()),
        read: |t, _, s, _| match Lang::from_tag(t) {
            Some(l) => {
                s.lang = Some(l);
                Ok(())
            }
            None => Err("expected en or zh-CN".into()),
        },
    },
    Field {
        key: "theme",
        write: |s, _| (s.theme != Theme::Auto).then(|| s.theme.name().into()),
        read: |t, _, s, _| match Theme::from_name(t) {
            Some(theme) => {
                s.theme = theme;
                Ok(())
            }
            None => Err(format!("expected one of {}", Theme::NAMES.join(", "))),
        },
    },
    Field {
        key: "meshes",
        write: |s, _| (s.meshes != MeshView::Both).then(|| s.meshes.name().into()),
        read: |t, _, s, _| match MeshView::named(t) {
            Some(m) => {
                s.meshes = m;
                Ok(())
            }
            None => Err(format!("expected one of {}", MeshView::NAMES.join(", "))),
        },
    },
    Field {
        key: "target",
        write: |s, _| {
            s.target.as_ref().map(|g| {
                let mode = match g.target_mode() {
                    Some(TargetMode::Pose) => "pose",
                    Some(TargetMode::Position) => "position",
                    _ => "axis",
                };
                let p = g.position.map(|x| x * 1e3);
                let r = g.rpy.map(f64::to_degrees);
                format!("{mode},{}", list([p[0], p[1], p[2], r[0], r[1], r[2]]))
            })
        },
        read: |t, _, s, _| {
            let (mode, rest) = t.split_once(',').unwrap_or((t, ""));
            let mode = match mode {
                "pose" => TargetMode::Pose,
                "axis" => TargetMode::PositionAxis,
                "position" => TargetMode::Position,
                _ => return Err(
                    "expected pose, axis or position, then x, y, z (mm), roll, pitch, yaw (deg)"
                        .into(),
                ),
            };
            let v = fixed::<6>(rest, "x, y, z (mm), roll, pitch, yaw (deg) after the mode")?;
            s.target = Some(IkGoal {
                position: [v[0] / 1e3, v[1] / 1e3, v[2] / 1e3],
                rpy: [v[3].to_radians(), v[4].to_radians(), v[5].to_radians()],
                mode: mode.name().into(),
            });
            Ok(())
        },
    },
    Field {
        key: "motion",
        write: |s, m| {
            s.motion
                .as_ref()
                .map(|motion| super::motion::write_link(motion, m, short))
        },
        read: |t, m, s, _| super::motion::read_link(t, m).map(|v| s.motion = Some(v)),
    },
    Field {
        key: "exercise",
        write: |s, _| s.exercise.clone(),
        read: |t, _, s, _| {
            super::exercise_code(t)?;
            s.exercise = Some(t.to_string());
            Ok(())
        },
    },
    Field {
        key: "student",
        write: |s, _| s.student.clone().filter(|id| !id.is_empty()),
        read: |t, _, s, _| {
            if t.is_empty() || t.chars().count() > 64 || t.chars().any(char::is_control) {
                return Err("a student's ID is 1 to 64 characters".into());
            }
            s.student = Some(t.to_string());
            Ok(())
        },
    },
    Field {
        key: "control",
        write: |s, _| {
            s.control
                .as_ref()
                .map(|c| super::control::write_link(c, short))
        },
        read: |t, _, s, _| super::control::read_link(t).map(|v| s.control = Some(v)),
    },
];

/// The model a link names, to be loaded before the rest of it is read.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum LinkModel {
    /// No model named: LittleRA.
    Default,
    /// A preset, by name (a known one).
    Preset(String),
    /// An edited model, packed (`m=`): base64url of its deflate-raw JSON.
    Packed(String),
    /// An edited model in a link of the first form (`json=`): its JSON.
    Json(String),
    /// A model that cannot be loaded: why.
    Bad(String),
}

/// What a link holds, read against its model.
#[derive(Clone, Debug)]
pub struct Restored {
    /// The state: defaults wherever the link had nothing good.
    pub state: PageState,
    /// Each field left out, as `key: problem`.
    pub problems: Vec<String>,
    /// The link's check: `Some(true)` when it matches, `Some(false)` when the link
    /// was cut short or changed after it was made, `None` without one.
    pub check: Option<bool>,
}

/// The pairs of a hash, `key=value` (percent-decoded), with or without the `#`.
fn pairs(hash: &str) -> Vec<(&str, String)> {
    hash.strip_prefix('#')
        .unwrap_or(hash)
        .split('&')
        .filter(|p| !p.is_empty())
        .map(|p| {
            let (k, v) = p.split_once('=').unwrap_or((p, ""));
            (k, decode(v))
        })
        .collect()
}

fn get<'a>(pairs: &'a [(&str, String)], key: &str) -> Option<&'a str> {
    pairs
        .iter()
        .find(|(k, _)| *k == key)
        .map(|(_, v)| v.as_str())
}

/// The model a hash names (see [`LinkModel`]).
#[must_use]
pub fn link_model(hash: &str) -> LinkModel {
    let p = pairs(hash);
    if let Some(packed) = get(&p, "m") {
        return if !packed.is_empty() && packed.bytes().all(is_base64url) {
            LinkModel::Packed(packed.to_string())
        } else {
            LinkModel::Bad("m: not a packed model (base64url)".into())
        };
    }
    match get(&p, "model") {
        None | Some("") => LinkModel::Default,
        Some("custom") => match get(&p, "json") {
            Some(json) => LinkModel::Json(json.to_string()),
            None => LinkModel::Bad("json: missing (model=custom needs the model's JSON)".into()),
        },
        Some(name) if presets::preset_json(name).is_some() => LinkModel::Preset(name.to_string()),
        Some(name) => LinkModel::Bad(format!(
            "model: unknown preset {name:?} (known: {})",
            presets::PRESETS.join(", ")
        )),
    }
}

fn is_base64url(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'-' || b == b'_'
}

/// The state a hash holds, read against `model` (the one [`link_model`] named,
/// loaded: `name` is the preset's name or `custom`).
#[must_use]
pub fn from_link(hash: &str, name: &str, model: &Model) -> Restored {
    let text = hash.strip_prefix('#').unwrap_or(hash);
    let p = pairs(text);
    let form = if get(&p, "v").is_some() {
        Form::Current
    } else {
        Form::First
    };
    let mut state = PageState::new(name, model);
    let mut problems = Vec::new();
    if let Some(v) = get(&p, "v") {
        if v != VERSION.to_string() {
            problems.push(format!("v: link format {v:?}, read as format {VERSION}"));
        }
    }
    let known = |k: &str| {
        ["c", "v", "m", "model", "json"].contains(&k) || FIELDS.iter().any(|f| f.key == k)
    };
    for (key, _) in &p {
        if !known(key) {
            problems.push(format!("{key}: not a field of a link, ignored"));
        }
    }
    for field in FIELDS {
        if let Some(value) = get(&p, field.key) {
            // Into a copy: a field is applied whole, or not at all.
            let mut next = state.clone();
            match (field.read)(value, model, &mut next, form) {
                Ok(()) => state = next,
                Err(why) => problems.push(format!("{}: {why}; ignored", field.key)),
            }
        }
    }
    problems.extend(state.fit(model));
    let check = get(&p, "c").map(|c| {
        let rest = text.split_once('&').map_or("", |(_, r)| r);
        text.starts_with("c=") && c == checksum(rest)
    });
    Restored {
        state,
        problems,
        check,
    }
}

/// The hash (without `#`) of `state` on `model`; `packed` is the packed model
/// JSON, needed when the state's model is `custom`.
pub fn to_link(state: &PageState, model: &Model, packed: Option<&str>) -> Result<String, String> {
    let mut parts = vec![format!("v={VERSION}")];
    if state.model == "custom" {
        let packed = packed.ok_or("m: an edited model needs its packed JSON")?;
        parts.push(format!("m={packed}"));
    } else {
        parts.push(format!("model={}", encode(&state.model)));
    }
    for field in FIELDS {
        if let Some(value) = (field.write)(state, model) {
            parts.push(format!("{}={}", field.key, encode(&value)));
        }
    }
    let body = parts.join("&");
    Ok(format!("c={}&{body}", checksum(&body)))
}

/// FNV-1a, 32 bits, as 8 hex digits: a check against links cut short or
/// changed, not a defence against forgery.
#[must_use]
pub fn checksum(text: &str) -> String {
    let mut h: u32 = 0x811c_9dc5;
    for b in text.bytes() {
        h ^= u32::from(b);
        h = h.wrapping_mul(0x0100_0193);
    }
    format!("{h:08x}")
}

/// Joint values as the page shows them: degrees or millimetres.
fn joint_list(v: &[f64], model: &Model) -> String {
    let kinds: Vec<JointType> = model.joints.iter().map(|j| j.kind).collect();
    v.iter()
        .zip(&kinds)
        .map(|(x, k)| short(to_display(*x, *k, Units::MmDeg)))
        .collect::<Vec<_>>()
        .join(",")
}

fn list<const N: usize>(v: [f64; N]) -> String {
    v.iter().map(|&x| short(x)).collect::<Vec<_>>().join(",")
}

/// A joint vector of the link's text, SI, whole or an error.
fn read_joints(key: &str, text: &str, model: &Model) -> Result<Vec<f64>, String> {
    let n = model.dof();
    let v = numbers(text).ok_or("not a list of finite numbers")?;
    if v.len() != n {
        return Err(format!(
            "{} values but {} has {n} joints",
            v.len(),
            model.name
        ));
    }
    let out: Vec<f64> = v
        .iter()
        .zip(&model.joints)
        .map(|(&x, j)| from_display(x, j.kind, Units::MmDeg))
        .collect();
    if key == "q" {
        if let Some(i) = out
            .iter()
            .zip(model.limits())
            .position(|(x, (lo, hi))| *x < lo - 1e-9 || *x > hi + 1e-9)
        {
            return Err(format!("joint {} is outside its limits", i + 1));
        }
    }
    Ok(out)
}

/// Exactly `N` finite numbers.
fn fixed<const N: usize>(text: &str, what: &str) -> Result<[f64; N], String> {
    numbers(text)
        .and_then(|v| <[f64; N]>::try_from(v).ok())
        .ok_or_else(|| format!("expected {what}"))
}

/// A number with at most 6 decimals, trailing zeros cut: `30`, `-12.5`.
fn short(x: f64) -> String {
    let s = format!("{x:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".to_string()
    } else {
        s.to_string()
    }
}

/// Percent-encodes everything but the unreserved characters (RFC 3986 section
/// 2.3) and the commas of lists.
pub(super) fn encode(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for b in text.bytes() {
        if b.is_ascii_alphanumeric() || b"-._~,".contains(&b) {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

/// Undoes [`encode`] (and `encodeURIComponent`); a bad escape stays as written.
fn decode(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut k = 0;
    while k < bytes.len() {
        if bytes[k] == b'%' && k + 2 < bytes.len() {
            let hex = std::str::from_utf8(&bytes[k + 1..k + 3]).unwrap_or("");
            if let Ok(b) = u8::from_str_radix(hex, 16) {
                out.push(b);
                k += 3;
                continue;
            }
        }
        out.push(bytes[k]);
        k += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

#[cfg(test)]
mod tests {
    use super::{decode, encode};

    #[test]
    fn percent_encoding_round_trips_any_text() {
        let text = "{\"a\": [1, -2.5e-3], \"b\": \"x&y=z #% \u{fc}\"}";
        assert_eq!(decode(&encode(text)), text);
        assert_eq!(decode("%7"), "%7");
        assert_eq!(decode("100%"), "100%");
        assert_eq!(encode("0,30,-45"), "0,30,-45");
    }
}
