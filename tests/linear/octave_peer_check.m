% Octave's eig, damp and margin on linear.mat against sailcone's linear.json (1e-8 relative).
% Called by tests/linear/octave_peer_test.sh; exits non-zero on the first disagreement.
function octave_peer_check(matfile, jsonfile)
  pkg load control
  load(matfile);
  doc = jsondecode(fileread(jsonfile));
  tol = 1e-8;
  eqs = doc.equilibria;
  if iscell(eqs), eqs = [eqs{:}]; end
  checked = 0;
  for mi = 1:numel(models)
    mdl = models(mi);
    % models(i) is equilibria(i) of linear.json (ids repeat: two III.A.1+ at two cone angles).
    e = eqs(mi);
    label = e.id;
    if ~isempty(e.branch), label = [label ' (' e.branch ')']; end
    if ~strcmp(label, mdl.id), fail('model %d is %s in linear.mat, %s in linear.json', mi, mdl.id, label); end
    check_model(mdl, e, tol);
    checked = checked + 1;
  end
  % The top level is the primary model, as `load linear.mat; sys = ss(A, B, C, D)` uses it.
  if ~strcmp(id, doc.primary), fail('top-level id %s, primary %s', id, doc.primary); end
  sys = ss(A, B, C, D);
  if numel(pole(sys)) ~= rows(A), fail('ss(A, B, C, D) has %d poles', numel(pole(sys))); end
  printf('%d models checked\n', checked);
end

function check_model(mdl, e, tol)
  A = mdl.A; B = mdl.B; C = mdl.C; D = mdl.D; A_open = mdl.A_open; K = mdl.K;
  sys = ss(A, B, C, D);
  % eig: every eigenvalue of A matched to sailcone's, nearest first.
  ev = eig(A);
  modes = e.modes;
  if iscell(modes), modes = [modes{:}]; end
  mine = arrayfun(@(m) complex(m.eigenvalue(1), m.eigenvalue(2)), modes);
  scale = max(abs(ev));
  for i = 1:numel(ev)
    [d, j] = min(abs(mine - ev(i)));
    if d > tol * scale, fail('%s eig %d: octave %g%+gi, sailcone %g%+gi', mdl.id, i, real(ev(i)), imag(ev(i)), real(mine(j)), imag(mine(j))); end
  end
  % damp: natural frequencies and damping ratios in increasing frequency.
  [wn, zeta] = damp(sys);
  wn_mine = [modes.natural_frequency]';
  zeta_mine = [modes.damping_ratio]';
  check_vector([mdl.id ' damp wn'], wn, sort(wn_mine), tol);
  [~, order] = sort(wn_mine);
  check_vector([mdl.id ' damp zeta'], sort_by(zeta, wn), zeta_mine(order), tol);
  if isempty(e.margins), return; end
  % margin: each loop broken at its input with the others closed, built here from A_open, B, K.
  loops = e.margins.loops;
  if iscell(loops), loops = [loops{:}]; end
  for i = 1:numel(loops)
    if ~loops(i).loop, continue; end
    others = setdiff(1:columns(B), i);
    Ai = A_open - B(:, others) * K(others, :);
    [gm, pm, wgm, wpm] = margin(ss(Ai, B(:, i), K(i, :), 0));
    check_optional(sprintf('%s loop %d gain margin', mdl.id, i), gm, loops(i).gain_margin, Inf, tol);
    check_optional(sprintf('%s loop %d gain margin frequency', mdl.id, i), wgm, loops(i).gain_margin_frequency, NaN, tol);
    check_scalar(sprintf('%s loop %d phase margin', mdl.id, i), pm, loops(i).phase_margin_deg, tol);
    check_optional(sprintf('%s loop %d phase margin frequency', mdl.id, i), wpm, loops(i).phase_margin_frequency, NaN, tol);
    % The static gain, which margin leaves out (w > 0 only): dcgain of the same loop.
    check_scalar(sprintf('%s loop %d dc gain', mdl.id, i), dcgain(ss(Ai, B(:, i), K(i, :), 0)), loops(i).dc_gain, tol);
    printf('%s loop %s: gm %.10g, pm %.10g deg, dc gain %.10g (octave) agree\n', mdl.id, loops(i).input, gm, pm, loops(i).dc_gain);
  end
end

function v = sort_by(x, key)
  [~, o] = sort(key);
  v = x(o);
end

function check_scalar(what, octave, mine, tol)
  if abs(octave - mine) > tol * max(1, abs(mine)), fail('%s: octave %.15g, sailcone %.15g', what, octave, mine); end
end

function check_vector(what, octave, mine, tol)
  octave = octave(:); mine = mine(:);
  if numel(octave) ~= numel(mine), fail('%s: %d values against %d', what, numel(octave), numel(mine)); end
  for i = 1:numel(mine)
    if abs(octave(i) - mine(i)) > tol * max(abs(mine)), fail('%s %d: octave %.15g, sailcone %.15g', what, i, octave(i), mine(i)); end
  end
end

% sailcone writes null where Octave has Inf (no crossing) or NaN (no frequency).
function check_optional(what, octave, mine, none, tol)
  if isempty(mine)
    if isnan(none)
      ok = isnan(octave);
    else
      ok = isinf(octave);
    end
    if ~ok, fail('%s: octave %.15g, sailcone none', what, octave); end
  else
    if abs(octave - mine) > tol * abs(mine), fail('%s: octave %.15g, sailcone %.15g', what, octave, mine); end
  end
end

function fail(varargin)
  fprintf(2, 'octave peer: %s\n', sprintf(varargin{:}));
  exit(1);
end
