maps: [simple]
starts: 1
seed: 1
strategies: [ssrg]
l0: &l0 {k0: 1, k1: 1, k2: 1, k3: 1, k4: 1, k5: 1, k6: 1, k7: 1, k8: 1, k9: 1}
l1: &l1 {k0: *l0, k1: *l0, k2: *l0, k3: *l0, k4: *l0, k5: *l0, k6: *l0, k7: *l0, k8: *l0, k9: *l0}
l2: &l2 {k0: *l1, k1: *l1, k2: *l1, k3: *l1, k4: *l1, k5: *l1, k6: *l1, k7: *l1, k8: *l1, k9: *l1}
l3: &l3 {k0: *l2, k1: *l2, k2: *l2, k3: *l2, k4: *l2, k5: *l2, k6: *l2, k7: *l2, k8: *l2, k9: *l2}
l4: &l4 {k0: *l3, k1: *l3, k2: *l3, k3: *l3, k4: *l3, k5: *l3, k6: *l3, k7: *l3, k8: *l3, k9: *l3}
l5: &l5 {k0: *l4, k1: *l4, k2: *l4, k3: *l4, k4: *l4, k5: *l4, k6: *l4, k7: *l4, k8: *l4, k9: *l4}
l6: &l6 {k0: *l5, k1: *l5, k2: *l5, k3: *l5, k4: *l5, k5: *l5, k6: *l5, k7: *l5, k8: *l5, k9: *l5}
l7: &l7 {k0: *l6, k1: *l6, k2: *l6, k3: *l6, k4: *l6, k5: *l6, k6: *l6, k7: *l6, k8: *l6, k9: *l6}
l8: &l8 {k0: *l7, k1: *l7, k2: *l7, k3: *l7, k4: *l7, k5: *l7, k6: *l7, k7: *l7, k8: *l7, k9: *l7}
