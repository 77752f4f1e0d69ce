-- docs/model.md §6.8: starts from the surface to below the robot's height, in the
-- study's medium and in the high-friction ("poppy-seed-like") medium
-- (mu_pp = 0.46, mu_bp = 0.55, the same particles): forward speed and wave
-- efficiency against the starting depth of the robot's bottom below the
-- levelled surface (0: lying on the surface; the robot's height, 0.054 m:
-- just buried).
--
-- Every start uses the subsurface scene with the robot free to sink or rise
-- (motion free_heave) and its `depth_m` parameter (the robot's top below the
-- surface) set to depth - height; the high-friction medium is the same scene
-- with mu_pp and mu_bp changed.
--
--   scincus script scripts/surface_vs_buried.lua [--full] [--values 0,0.015,...]
-- Writes <out>/surface_vs_buried.csv, surface_vs_buried.png (speed) and
-- surface_vs_buried_eta.png.
local X = require("experiment")

local o = X.parse{name = "surface_vs_buried", values = {0.0, 0.015, 0.03, 0.045, 0.06, 0.094},
                  usage = "depths of the robot's bottom below the surface in m (default 0 to 0.094; "
                          .. "0.094 is the study's subsurface start, top 4 cm down)"}
local spec = X.scenes(o, {{label = "subsurface", file = X.scene_file("subsurface_swim", o.full)}})[1]
local scene = X.load(spec.file, o)
scene:set("robot.motion", "free_heave")
local height = scene:get("robot.height_m")
local media = {
  {label = string.format("study medium (mu_pp %g, mu_bp %g)", scene:get("mu_pp"), scene:get("mu_bp")), set = {}},
  {label = "high friction (mu_pp 0.46, mu_bp 0.55)", set = {mu_pp = 0.46, mu_bp = 0.55}},
}

local rows, series_v, series_eta = {}, {}, {}
for mi, m in ipairs(media) do
  local sets = {}
  for k, d in ipairs(o.values) do
    sets[k] = {depth_m = d - height}
    for key, v in pairs(m.set) do sets[k][key] = v end
  end
  local results = X.sweep(scene, sets, o, "medium_" .. mi)
  local depth_mm, v, eta = {}, {}, {}
  for k, r in ipairs(results) do
    local row = {
      medium = m.label,
      bottom_depth_m = o.values[k],
      top_depth_m = o.values[k] - height,
      forward_speed_m_s = X.num(r.summary, "forward_speed_m_s"),
      wave_efficiency = X.num(r.summary, "wave_efficiency"),
      body_lengths_per_cycle = X.num(r.summary, "body_lengths_per_cycle"),
      max_joint_torque_N_m = X.num(r.summary, "max_joint_torque_N_m"),
      status = r.status,
    }
    rows[#rows + 1] = row
    depth_mm[k], v[k], eta[k] = 1000 * row.bottom_depth_m, row.body_lengths_per_cycle, row.wave_efficiency
  end
  series_v[#series_v + 1] = {x = depth_mm, y = v, label = m.label}
  series_eta[#series_eta + 1] = {x = depth_mm, y = eta, label = m.label}
end

local columns = {"medium", "bottom_depth_m", "top_depth_m", "forward_speed_m_s", "wave_efficiency",
                 "body_lengths_per_cycle", "max_joint_torque_N_m", "status"}
scincus.write_csv(o.out .. "/surface_vs_buried.csv", {columns = columns, rows = rows})
local title = string.format(" (robot height %g mm)", 1000 * height) .. X.size_note(o, " (reduced scene)")
-- The key at the bottom: the media's curves lie high and low with a gap between.
X.plot{file = o.out .. "/surface_vs_buried.png", series = series_v, key = "bottom center",
       title = "Speed against starting depth" .. title,
       xlabel = "starting depth of the robot's bottom below the surface (mm)",
       ylabel = "forward speed (body lengths per cycle)"}
X.plot{file = o.out .. "/surface_vs_buried_eta.png", series = series_eta, key = "bottom center",
       title = "Wave efficiency against starting depth" .. title,
       xlabel = "starting depth of the robot's bottom below the surface (mm)",
       ylabel = "wave efficiency eta = v_x / v_w (1)"}
print()
X.print_table(columns, rows)
