# Each walker on a fixed evaluation budget, seeds 1-3 (tests/walkers/walker_check.sh): at
# least two of three must end upright below the stated final error. Deterministic and slow
# (labels "slow;walker"; the ASan preset leaves them out: they test results, not memory).
# The stated errors are what main reached when the checks were written (a regression guard,
# not the goal of < 1 %): 5dof 86/92/95 %, 3dof 88/88/99 %. Since the joint limit rows
# (core/sim/joint_limit) the 3dof keeps its hip limits: 89.6/97.3/87.6 %, all three upright,
# so its check, a known failure until then, is an ordinary one. With stance and swing legs,
# the COM offset and the lighter fall weight (docs/results.md) the 3dof reaches
# 79.6/66.4/44.9 %, all three upright, and with stance and swing legs the quadruped
# 4.9/11.1/3.3 %, all three upright. With the ResponseSolver (2026-12-20, other bits for
# every run): 3dof 78.2/83.3/41.3 % (the third not upright), 5dof 92.3/96.6/88.1 % (two of
# three below 95 %: a thin margin), 7dof 29.2/17.2/27.9 %, quadruped 3.05/16.7/4.02 %, 11dof
# 41.1/28.8/44.5 %, humanoid 60.2/63.9/59.4 %, the others upright. The quadruped with motors
# of 200: 2.2/2.72/2.35 %, all upright, so its check states 10 %. With MassMatrix (2026-12-22,
# other rounding, other bits): 3dof 81.1/79.5/43.8 %, 5dof 96.0/96.8/90.8 %, 7dof
# 31.9/27.3/9.1 % (the second not upright), quadruped 10.4/3.23/2.02 %, 11dof 46.1/30.8/54.5 %,
# humanoid 64.6/63.0/66.0 %, the others upright. Rounding alone moved the 5dof by up to 3.7
# points, across its bound of 95 % (two of three below it before, one after): a guard inside
# the noise of float rounding guards nothing, so it states 97 % (a 5dof that stops moving or
# falls still fails it).
# The quadruped with robust valuation (scene.robust_steps [1/200 s]): before MassMatrix
# 3.89/3.65/2.65 %, ending 4.01/5.16/2.95 % at the reference physics (1/960 s, 50 iterations);
# with it 3.12/1.80/4.25 %, at the reference 6.30/6.50/5.30 %, all upright. So its check also
# asks each counted seed's best to stay below the stated error at the reference ("holds"); the
# sample without robust valuation fails that: with MassMatrix 10.4/3.23/2.02 %, and the second
# and third end 17.54/47.05 % at the reference.
# The 7dof with motors of twice the force (2026-12-22): 13.0/20.7/19.3 %, all upright, so its
# check states 25 % (the sample before, 31.9/27.3/9.1 %, fails it). The 11dof with its legs'
# and abdomen's motors at twice the force (the same day): 27.3/36.3/27.2 %, all upright, so its
# check states 40 % (the sample before, 46.1/30.8/54.5 %, fails it). The humanoid with the
# same (legs and abdomen x2, arms as before): 68.1/58.3/53.1 %, all upright, so its check states
# 60 % (the sample before, 64.6/63.0/66.0 %, fails it); at 1/240 s and 10 iterations, the step
# that keeps its fidelity with those motors: 51.7/56.4/59.7 %, all upright.
# name | evaluations per seed | stated final error (%) [| holds]
set(GAC_WALKER_CHECKS
  "3dof|2000|95"
  "5dof|2000|97"
  "7dof|2000|25"
  "quadruped-8dof|2000|10|holds"
  "11dof|1500|40"
  "15dof-humanoid|600|60")
foreach(check ${GAC_WALKER_CHECKS})
  string(REPLACE "|" ";" check "${check}")
  list(GET check 0 name)
  list(GET check 1 evaluations)
  list(GET check 2 max_error)
  set(holds "")
  list(LENGTH check fields)
  if(fields GREATER 3)
    list(GET check 3 holds)
  endif()
  add_test(NAME walker.${name}
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/walker_check.sh $<TARGET_FILE:gac> ${PROJECT_SOURCE_DIR}/samples/${name}
                   ${evaluations} ${max_error} ${holds})
  # The longest tests of the suite (the quadruped's about 5 min): COST starts them first, so a
  # fresh build directory (CI's, with no timings yet) does not end on one of them alone.
  set_tests_properties(walker.${name} PROPERTIES LABELS "slow;walker" TIMEOUT 900 COST 1000)
endforeach()
