"""A hand-made run folder holding a battery.csv (docs/model.md §22) and its manifest.json, for
the battery's tests before and besides the runs that write one."""

import hashlib
import json

HEADER = ("area,month,hour,p_base_mw,u_up_mw,u_down_mw,e_up_mwh,e_down_mwh,alpha_per_h,"
          "p_base_lo_mw,p_base_hi_mw,u_up_lo_mw,u_up_hi_mw,u_down_lo_mw,u_down_hi_mw,"
          "e_up_lo_mwh,e_up_hi_mwh,e_down_lo_mwh,e_down_hi_mwh,u_up_refined_mw,u_down_refined_mw,"
          "e_up_refined_mwh,e_down_refined_mwh,u_up_refined_lo_mw,u_up_refined_hi_mw,"
          "u_down_refined_lo_mw,u_down_refined_hi_mw,e_up_refined_lo_mwh,e_up_refined_hi_mwh,"
          "e_down_refined_lo_mwh,e_down_refined_hi_mwh")


def battery_text(hours_of, refined_share=1.0):
    """battery.csv of {(area, month): (alpha, [24 x (p_base, u_up, u_down, e_up, e_down)])};
    the intervals are the values ± 10 %; the refined battery's limits are refined_share of
    the SPEC battery's."""
    lines = [HEADER]
    for (area, month), (alpha, hours) in hours_of.items():
        for hour, values in enumerate(hours):
            band = [f"{v * k:.6f}" for v in values for k in (0.9, 1.1)]
            refined = [v * refined_share for v in values[1:]]
            refined_band = [f"{v * k:.6f}" for v in refined for k in (0.9, 1.1)]
            lines.append(",".join([area, str(month), str(hour)]
                                  + [f"{v:.6f}" for v in values] + [f"{alpha:.9f}"] + band
                                  + [f"{v:.6f}" for v in refined] + refined_band))
    return "\n".join(lines) + "\n"


def write_run_folder(folder, hours_of, extra=(), refined_share=1.0):
    """A run folder: battery.csv, the (name, text) files of `extra` and manifest.json last."""
    folder.mkdir(parents=True, exist_ok=True)
    files = [("battery.csv", battery_text(hours_of, refined_share)), *extra]
    for name, text in files:
        (folder / name).write_text(text)
    manifest = {"fingerprint": "", "files": [
        {"name": name, "sha256": hashlib.sha256(text.encode()).hexdigest()}
        for name, text in files]}
    (folder / "manifest.json").write_text(json.dumps(manifest))
    return folder


def constant_hours(p_base, u_up, u_down, e_up, e_down):
    return [(p_base, u_up, u_down, e_up, e_down)] * 24
