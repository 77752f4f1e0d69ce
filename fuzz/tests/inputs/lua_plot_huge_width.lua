-- plot{width = 1e300}: static_cast<int> of a double out of int's range is
-- undefined behaviour (the range check came after the cast; UBSan reports it).
for _, opt in ipairs({{width = 1e300}, {height = 0/0}, {width = -1e300}}) do
  opt.file = scincus.out_dir .. "/p.png"
  opt.x, opt.y = {1, 2}, {1, 2}
  local ok, err = pcall(scincus.plot, opt)
  assert(not ok and tostring(err):find("between 50 and 10000 pixels", 1, true), tostring(err))
end
