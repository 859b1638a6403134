#include <dragon.h>
#include <stdio.h>
#include <string.h>
int main(void){
  for (int v = 0; v < 2; ++v) {
  dragon_model_t m = dragon_model_default();
  m.benches = 1100; m.start_turn = 60; m.pitch = v ? 0.5 : 0.6; m.head_speed = 2;
  if (dragon_model_check(&m, NULL, 0, NULL, 0)) { printf("bad\n"); return 1; }
  dragon_collide_opts_t P = {0}, D = {0}, A = {0}; P.plain = 1; A.all_pairs = 1; dragon_collision_t p, d, a;
  double t1; dragon_head_time_at_radius(&m, 2.0, &t1);
  int sp = dragon_collide_first_ex(&m, 0, t1, 1e-9, &P, &p);
  int sd = dragon_collide_first_ex(&m, 0, t1, 1e-9, &D, &d);
  int sa = dragon_collide_first_ex(&m, 0, t1, 1e-9, &A, &a);
  printf("N=1100: plain %d t=%.9f steps %d hash %llx | default %d t=%.9f steps %d hash %llx front_from %.3f | all %d t=%.9f\n", sp, p.t_hi, P.steps, (unsigned long long)P.steps_hash, sd, d.t_hi, D.steps, (unsigned long long)D.steps_hash, D.front_from, sa, a.t_hi);
  }
}
