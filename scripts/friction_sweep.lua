-- docs/model.md §6.3: the effect of the particle-particle friction mu_pp and of the
-- particle-body friction mu_bp on the wave efficiency eta (subsurface), each
-- swept with the other held at the scene's value.
--
--   scincus script scripts/friction_sweep.lua [--full] [--mu-pp 0,0.1,...] [--mu-bp 0.1,0.2,...]
-- Writes <out>/friction_sweep.csv and friction_sweep.png (eta against mu, one
-- line for each swept coefficient).
local X = require("experiment")

local o = X.parse{name = "friction_sweep",
                  usage = "not used (see --mu-pp and --mu-bp)",
                  options = {["mu-pp"] = "mu_pp values (default 0,0.1,0.2,0.3,0.4,0.5)",
                             ["mu-bp"] = "mu_bp values (default 0.1,0.2,0.3,0.4,0.5,0.6)"}}
local mu_pp = o.extra["mu-pp"] and X.numbers(o.extra["mu-pp"]) or {0.0, 0.1, 0.2, 0.3, 0.4, 0.5}
local mu_bp = o.extra["mu-bp"] and X.numbers(o.extra["mu-bp"]) or {0.1, 0.2, 0.3, 0.4, 0.5, 0.6}
local scene_spec = X.scenes(o, {{label = "subsurface", file = X.scene_file("subsurface_swim", o.full)}})[1]
local scene = X.load(scene_spec.file, o)
local held_pp, held_bp = scene:get("mu_pp"), scene:get("mu_bp")

local sets, varied = {}, {}
for _, v in ipairs(mu_pp) do
  sets[#sets + 1] = {mu_pp = v, mu_bp = held_bp}
  varied[#sets] = "mu_pp"
end
for _, v in ipairs(mu_bp) do
  sets[#sets + 1] = {mu_pp = held_pp, mu_bp = v}
  varied[#sets] = "mu_bp"
end
local results = X.sweep(scene, sets, o, "runs")

local rows = {}
for k, r in ipairs(results) do
  rows[k] = {
    varied = varied[k],
    mu = sets[k][varied[k]],
    mu_pp = sets[k].mu_pp,
    mu_bp = sets[k].mu_bp,
    forward_speed_m_s = X.num(r.summary, "forward_speed_m_s"),
    wave_efficiency = X.num(r.summary, "wave_efficiency"),
    body_lengths_per_cycle = X.num(r.summary, "body_lengths_per_cycle"),
    status = r.status,
  }
end

local columns = {"varied", "mu_pp", "mu_bp", "forward_speed_m_s", "wave_efficiency", "body_lengths_per_cycle",
                 "status"}
scincus.write_csv(o.out .. "/friction_sweep.csv", {columns = columns, rows = rows})
local x1, y1 = X.xy(rows, "mu", "wave_efficiency", "varied", "mu_pp")
local x2, y2 = X.xy(rows, "mu", "wave_efficiency", "varied", "mu_bp")
X.plot{file = o.out .. "/friction_sweep.png",
       series = {{x = x1, y = y1, label = string.format("mu_pp varied (mu_bp = %g)", held_bp)},
                 {x = x2, y = y2, label = string.format("mu_bp varied (mu_pp = %g)", held_pp)}},
       title = "Wave efficiency against friction" .. X.size_note(o),
       xlabel = "friction coefficient mu (1)", ylabel = "wave efficiency eta = v_x / v_w (1)"}
print()
X.print_table(columns, rows)
