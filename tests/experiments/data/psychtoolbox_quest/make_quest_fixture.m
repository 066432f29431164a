% Makes the QUEST fixture of tests/experiments/quest_psychtoolbox_test.cpp with
% Psychtoolbox-3's own QUEST (Debian's octave-psychtoolbox-3 3.0.18.12):
%   octave-cli -q make_quest_fixture.m
% run in this folder. It writes two files of one recorded sequence of 40 (level, answer)
% pairs, all on the posterior's grid, with QuestMean, QuestSd, QuestMode and QuestQuantile
% (0.025, 0.5, 0.975) after every trial, all in log10 units:
%   quest_stock.csv     - Psychtoolbox as shipped;
%   quest_exact_eps.csv - the same, but with the psychometric function's offset q.xThreshold
%                         set to its closed form instead of QuestRecompute's linear
%                         interpolation on the grid (4.1e-6 log10 off for these parameters):
%                         depthcue uses the closed form, so this file tests the posterior
%                         arithmetic alone.
addpath('/usr/share/psychtoolbox-3/Quest');
tGuess = log10(15); tGuessSd = 0.5; pThreshold = 0.82; beta = 3.5; delta = 0.01; gamma = 0.5;
grain = 0.01; range = 5;

% The sequence: QUEST's own mean placement rounded to the grid, every fifth trial 0.3 log10
% above it (a harder sequence than placement alone), answered by a Weibull observer with
% threshold log10(25) drawn from Octave's seeded generator. It is recorded in the files, so
% the test needs none of this.
rand('twister', 20261219);
q = QuestCreate(tGuess, tGuessSd, pThreshold, beta, delta, gamma, grain, range);
levels = zeros(1, 40); answers = zeros(1, 40);
for t = 1:40
  k = round((QuestMean(q) - tGuess) / grain);
  if mod(t, 5) == 0
    k = k + 30;
  end
  levels(t) = k;
  x = k * grain + tGuess;
  p = delta * gamma + (1 - delta) * (1 - (1 - gamma) * exp(-10^(beta * (x - log10(25)))));
  answers(t) = rand() < p;
  q = QuestUpdate(q, x, answers(t));
end

function writeFixture(name, q, tGuess, grain, levels, answers)
  f = fopen(name, 'w');
  fprintf(f, 'trial,level_grid_index,answer,mean_log10,sd_log10,mode_log10,q025_log10,q50_log10,q975_log10\n');
  fprintf(f, '0,,,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n', QuestMean(q), QuestSd(q), QuestMode(q), ...
          QuestQuantile(q, 0.025), QuestQuantile(q, 0.5), QuestQuantile(q, 0.975));
  for t = 1:numel(levels)
    q = QuestUpdate(q, levels(t) * grain + tGuess, answers(t));
    fprintf(f, '%d,%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n', t, levels(t), answers(t), ...
            QuestMean(q), QuestSd(q), QuestMode(q), QuestQuantile(q, 0.025), ...
            QuestQuantile(q, 0.5), QuestQuantile(q, 0.975));
  end
  fclose(f);
end

stock = QuestCreate(tGuess, tGuessSd, pThreshold, beta, delta, gamma, grain, range);
writeFixture('quest_stock.csv', stock, tGuess, grain, levels, answers);

% QuestRecompute's last steps with the closed-form offset: p(T) = pThreshold exactly.
exact = stock;
A = (1 - delta - pThreshold + delta * gamma) / ((1 - delta) * (1 - gamma));
exact.xThreshold = log10(-log(A)) / beta;
exact.p2 = delta * gamma + (1 - delta) * (1 - (1 - gamma) * exp(-10.^(beta * (exact.x2 + exact.xThreshold))));
exact.s2 = fliplr([1 - exact.p2; exact.p2]);
writeFixture('quest_exact_eps.csv', exact, tGuess, grain, levels, answers);
printf('xThreshold: interpolated %.17g, closed form %.17g, difference %.3g\n', ...
       stock.xThreshold, exact.xThreshold, stock.xThreshold - exact.xThreshold);
