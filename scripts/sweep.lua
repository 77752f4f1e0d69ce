-- A sweep of one scene from the command line, on this machine or as a Slurm
-- job array (README.md, "Sweeps on a cluster (Slurm)"):
--
--   scincus script scripts/sweep.lua SCENE.yaml [--values KEY=A,B,...]... [--set-list FILE]
--       [--set KEY=VALUE]... [--out DIR] [--backend local|slurm] [--jobs N] [--threads N]
--       [--cores N] [--ntasks N] [--nodes N] [--memory SIZE] [--time LIMIT] [--partition NAME]
--       [--sbatch-arg ARG]... [--checkpoint-every S] [--prepare auto|yes|no] [--poll S] [--no-wait] [--show K1,K2,...] [--quiet]
--
-- The sets: every combination of the --values lists (the first varies
-- slowest), or one per line of --set-list FILE (KEY=VALUE pairs separated by
-- spaces; # starts a comment). Values are YAML text, as with --set. Writes
-- DIR/sweep.csv (run, the swept keys, status, error, and every number,
-- string and boolean of each run's summary) and prints a short table. Exit
-- code 3 when a run did not finish (the CSV is written all the same).
-- With --backend slurm the same command again resubmits only the runs not
-- finished, or with --no-wait submits and returns at once.
local X = require("experiment")

local usage = [=[
usage: scincus script sweep.lua SCENE.yaml [--values KEY=A,B,...]... [--set-list FILE] [--set KEY=VALUE]...
         [--out DIR] [--backend local|slurm] [--jobs N] [--threads N] [--quiet] [--show K1,K2,...]
       Slurm: [--cores N] [--ntasks N] [--nodes N] [--memory SIZE] [--time LIMIT] [--partition NAME]
         [--sbatch-arg ARG]...
         [--checkpoint-every S] [--prepare auto|yes|no] [--poll S] [--no-wait]
]=]

local function fail(message)
  io.stderr:write("sweep.lua: " .. message .. "\n" .. usage)
  error("bad arguments", 0)
end

local o = {values = {}, sets = {}, backend = "local", sbatch_args = {}, wait = true, quiet = false}
do
  local a = scincus.args
  local i = 1
  local function value()
    i = i + 1
    if a[i] == nil then fail(a[i - 1] .. " needs a value") end
    return a[i]
  end
  local function count(name, text)
    local n = math.tointeger(tonumber(text))
    if not n or n < 1 then fail(name .. " needs a positive integer, got '" .. text .. "'") end
    return n
  end
  while i <= #a do
    local k = a[i]
    if k == "--values" then
      local key, list = value():match("^([^=]+)=(.+)$")
      if not key then fail("--values takes KEY=A,B,...") end
      o.values[#o.values + 1] = {key = key, values = X.split(list)}
    elseif k == "--set-list" then o.set_list = value()
    elseif k == "--set" then
      local key, v = value():match("^([^=]+)=(.*)$")
      if not key then fail("--set takes KEY=VALUE") end
      o.sets[#o.sets + 1] = {key, v}
    elseif k == "--out" then o.out = value()
    elseif k == "--backend" then o.backend = value()
    elseif k == "--jobs" then o.jobs = count(k, value())
    elseif k == "--threads" then o.threads = count(k, value())
    elseif k == "--cores" then o.cores = count(k, value())
    elseif k == "--ntasks" then o.ntasks = count(k, value())
    elseif k == "--nodes" then o.nodes = count(k, value())
    elseif k == "--memory" then o.memory = value()
    elseif k == "--time" then o.time = value()
    elseif k == "--partition" then o.partition = value()
    elseif k == "--sbatch-arg" then o.sbatch_args[#o.sbatch_args + 1] = value()
    elseif k == "--checkpoint-every" then
      o.checkpoint_every = tonumber(value())
      if not o.checkpoint_every then fail("--checkpoint-every needs a number of seconds") end
    elseif k == "--prepare" then
      local p = value()
      if p == "yes" then o.prepare = true elseif p == "no" then o.prepare = false
      elseif p == "auto" then o.prepare = "auto" else fail("--prepare takes auto, yes or no") end
    elseif k == "--poll" then
      o.poll_s = tonumber(value())
      if not o.poll_s then fail("--poll needs a number of seconds") end
    elseif k == "--no-wait" then o.wait = false
    elseif k == "--show" then o.show = X.split(value())
    elseif k == "--quiet" then o.quiet = true
    elseif k == "--help" or k == "-h" then
      io.write(usage)
      return
    elseif k:sub(1, 2) == "--" then fail("unknown option " .. k)
    elseif o.scene == nil then o.scene = k
    else fail("unexpected argument '" .. k .. "'") end
    i = i + 1
  end
end
if o.scene == nil then fail("needs a scene file") end
if #o.values > 0 and o.set_list then fail("give --values or --set-list, not both") end
if #o.values == 0 and not o.set_list then fail("needs --values KEY=A,B,... or --set-list FILE") end

-- The sets, and the swept keys in order.
local sets, keys = {}, {}
if o.set_list then
  local f = io.open(o.set_list, "r")
  if not f then fail("cannot read --set-list " .. o.set_list) end
  local seen = {}
  local line_number = 0
  for line in f:lines() do
    line_number = line_number + 1
    line = line:gsub("#.*$", "")
    local set, any = {}, false
    for pair in line:gmatch("%S+") do
      local key, v = pair:match("^([^=]+)=(.*)$")
      if not key then fail(o.set_list .. ":" .. line_number .. ": '" .. pair .. "' is not KEY=VALUE") end
      set[key] = v
      any = true
      if not seen[key] then seen[key] = true; keys[#keys + 1] = key end
    end
    if any then sets[#sets + 1] = set end
  end
  f:close()
  if #sets == 0 then fail(o.set_list .. " holds no sets") end
else
  sets = {{}}
  for _, v in ipairs(o.values) do
    keys[#keys + 1] = v.key
    local grown = {}
    for _, set in ipairs(sets) do
      for _, value in ipairs(v.values) do
        local s = {}
        for k2, v2 in pairs(set) do s[k2] = v2 end
        s[v.key] = value
        grown[#grown + 1] = s
      end
    end
    sets = grown
  end
end

local scene = scincus.load(o.scene)
for _, kv in ipairs(o.sets) do scene:set(kv[1], kv[2]) end
local out = o.out or ((scincus.sandbox and scincus.out_dir or "runs") .. "/sweep_" .. scene:name())
scincus.mkdir(out)

local options = {backend = o.backend, out = out, jobs = o.jobs, threads = o.threads, quiet = o.quiet,
                 check = false, series = false}
if o.backend ~= "local" then
  options.cores, options.memory, options.time, options.partition = o.cores, o.memory, o.time, o.partition
  options.ntasks, options.nodes = o.ntasks, o.nodes
  options.checkpoint_every, options.prepare, options.poll_s, options.wait =
      o.checkpoint_every, o.prepare, o.poll_s, o.wait
  if #o.sbatch_args > 0 then options.sbatch_args = o.sbatch_args end
end
local results = scincus.sweep(scene, sets, options)

if not o.wait then
  if results.job_id then
    print(string.format("submitted %d of %d runs as Slurm job %s (script %s)", #results.submitted, results.runs,
                        results.job_id, results.script))
    print("run the same command without --no-wait to wait for it and gather the results into " .. out ..
          "/sweep.csv")
  else
    print("every run finished earlier: run the same command without --no-wait to gather them")
  end
  return
end

-- One CSV row per run: the swept keys, status, error and the summary's scalars.
local summary_keys, seen = {}, {}
for _, r in ipairs(results) do
  for k, v in pairs(r.summary or {}) do
    local t = type(v)
    if (t == "number" or t == "string" or t == "boolean") and k ~= "status" and not seen[k] then
      seen[k] = true
      summary_keys[#summary_keys + 1] = k
    end
  end
end
table.sort(summary_keys)
local columns = {"run"}
for _, k in ipairs(keys) do columns[#columns + 1] = k end
columns[#columns + 1] = "status"
columns[#columns + 1] = "error"
for _, k in ipairs(summary_keys) do columns[#columns + 1] = k end
local rows, failed = {}, 0
for i, r in ipairs(results) do
  local row = {run = i, status = r.status, error = r.error and r.error:gsub("%s+", " ") or ""}
  for _, k in ipairs(keys) do row[k] = sets[i][k] end
  for _, k in ipairs(summary_keys) do
    local v = r.summary[k]
    if type(v) == "boolean" then v = tostring(v) end
    row[k] = v
  end
  rows[i] = row
  if r.status ~= "ok" then
    failed = failed + 1
    io.stderr:write(string.format("sweep.lua: run %d %s: %s\n", i, r.status, r.error or "?"))
  end
end
scincus.write_csv(out .. "/sweep.csv", {columns = columns, rows = rows})

local shown = {"run"}
for _, k in ipairs(keys) do shown[#shown + 1] = k end
shown[#shown + 1] = "status"
for _, k in ipairs(o.show or {"sim_time_s", "forward_speed_m_s", "wave_efficiency", "peak_acceleration_g"}) do
  if seen[k] then shown[#shown + 1] = k end
end
X.print_table(shown, rows)
print(out .. "/sweep.csv")
if failed > 0 then
  io.stderr:write(string.format("sweep.lua: %d of %d runs did not finish\n", failed, #results))
  if os.exit then os.exit(3) end  -- (a sandbox has no os.exit)
  error("runs did not finish", 0)
end
