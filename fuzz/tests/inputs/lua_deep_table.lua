-- Tables nested 45 (95) deep given to the scene API (write_json): yaml_value (json_value)
-- pushed one value per level past the 20 stack slots a C function is given.
local t = 0.027
for i = 1, 45 do t = {t} end
local s = scincus.load("tiny.yaml")
local ok, err = pcall(s.set, s, "robot.center_m", t)
assert(not ok and tostring(err):find("center_m", 1, true), tostring(err))
local u = {}
for i = 1, 95 do u = {a = u, b = {1, 2}} end
assert(pcall(scincus.write_json, scincus.out_dir .. "/deep.json", u))
