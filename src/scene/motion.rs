//! The motion's tool path (the Motion panel's trajectory, `state.motion`): a thin
//! tube through the sampled tool positions, and a marker where the motion starts,
//! so the reader sees the whole move while the arm plays it.

use glam::DVec3;

use super::parts::Sizes;
use super::{palette, Marker, Rgb, Scene, Segment};
use crate::page_state::Motion;

/// Appends the path of `motion` (nothing without one planned).
pub(super) fn path(motion: &Motion, sizes: &Sizes, scene: &mut Scene) {
    let points: Vec<DVec3> = motion
        .path
        .chunks_exact(3)
        .map(|p| DVec3::new(p[0], p[1], p[2]))
        .collect();
    let color = palette::path();
    for w in points.windows(2) {
        if (w[1] - w[0]).length() > 1e-9 {
            scene.segments.push(Segment {
                from: w[0],
                to: w[1],
                radius: sizes.triad_radius * 0.8,
                color,
            });
        }
    }
    if let (Some(&first), Some(&last)) = (points.first(), points.last()) {
        for (p, other) in [(first, Rgb::hex(0xffffff)), (last, color)] {
            scene.markers.push(Marker {
                center: p,
                radius: sizes.com * 0.7,
                colors: [color, other],
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::model::presets;
    use crate::page_state::{Motion, PageState};
    use crate::scene::{build, palette};

    #[test]
    fn the_view_draws_the_tool_path() {
        let arm = presets::littlera();
        let mut s = PageState::new("littlera", &arm);
        let without = build(&arm, &s);
        s.motion = Some(Motion {
            kind: "quintic".into(),
            from: vec![0.0; 5],
            to: vec![0.0, 1.0, -1.5, 0.5, 0.0],
            duration: 2.0,
            time: 0.5,
            path: vec![0.1, 0.0, 0.2, 0.12, 0.01, 0.19],
        });
        let with = build(&arm, &s);
        let path = palette::path();
        let tube: Vec<_> = with.segments.iter().filter(|x| x.color == path).collect();
        assert_eq!(tube.len(), 1, "one segment between the two points");
        assert_eq!(tube[0].from.to_array(), [0.1, 0.0, 0.2]);
        assert_eq!(
            with.markers.len(),
            without.markers.len() + 2,
            "its two ends"
        );
        assert_eq!(with.segments.len(), without.segments.len() + 1);
    }
}
