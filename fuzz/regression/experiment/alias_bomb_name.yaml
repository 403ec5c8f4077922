maps: [experiment.yaml]
starts: 1
seed: 1
strategies: [ssrg]
name:
  - &s0 [x, x, x, x, x, x, x, x, x, x]
  - &s1 [*s0, *s0, *s0, *s0, *s0, *s0, *s0, *s0, *s0, *s0]
  - &s2 [*s1, *s1, *s1, *s1, *s1, *s1, *s1, *s1, *s1, *s1]
  - &s3 [*s2, *s2, *s2, *s2, *s2, *s2, *s2, *s2, *s2, *s2]
  - &s4 [*s3, *s3, *s3, *s3, *s3, *s3, *s3, *s3, *s3, *s3]
  - &s5 [*s4, *s4, *s4, *s4, *s4, *s4, *s4, *s4, *s4, *s4]
  - &s6 [*s5, *s5, *s5, *s5, *s5, *s5, *s5, *s5, *s5, *s5]
  - &s7 [*s6, *s6, *s6, *s6, *s6, *s6, *s6, *s6, *s6, *s6]
  - &s8 [*s7, *s7, *s7, *s7, *s7, *s7, *s7, *s7, *s7, *s7]
