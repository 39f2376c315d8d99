# Two people side by side at the rig's centre, 1.2 m apart, for the live two-person rostest
# (fusion_two_people.test): one squats, the other moves their arms; both are there from the
# start, so that they are tracked at once.
name: two_side_by_side
people:
  - motion: builtin:squats
    duration: 20.0
    y: -0.6
  - motion: builtin:arms
    duration: 20.0
    y: 0.6
