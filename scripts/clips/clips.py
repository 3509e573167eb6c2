import sys
from clipgen import write, hold
from bend import command as bend
OUT = sys.argv[1]
def c(j, a): return round(bend(j, a)[1], 3)
def lin(angle, limit): return round(angle / limit, 3)   # a swing or twist: angle / its limit

# ------------------------------------------------------------------ wave
E90 = c('elbow', 90)
wave_pron = [(0, 0), (1, 0), (1.2, 0.6), (1.6, 0), (2, 0.6), (2.4, 0), (2.8, 0.6), (3.2, 0), (5, 0)]
wave_sup = [(0, 0), (1.2, 0), (1.6, 0.55), (2, 0), (2.4, 0.55), (2.8, 0), (3.2, 0.55), (3.4, 0), (5, 0)]
write(f'{OUT}/wave.xml', 'wave', 5, True, f'''
sinew clip for models/human.xml: a friendly wave with the left hand, looping every 5 s.

0.0-0.8 s  raise: the left arm goes out to the side and up (shoulder abduction 100 deg,
           deltoid_l {lin(100, 170)}) a little forward (flexion 20, anterior_deltoid_l {lin(20, 170)}),
           turned outward 80 deg (infraspinatus_l {lin(80, 90)}) so that the elbow, bent to
           90 deg (biceps_l {E90}), holds the forearm upright, palm forward.
1.0-3.4 s  wave three times: the forearm sways from side to side (elbow 70 to 110 deg) and
           turns the hand to and fro with it, pronator_teres_l (0.6: 48 deg) and supinator_l
           (0.55: 47 deg) in turn, while the wrist flicks (radial and ulnar deviation).
3.4-4.4 s  lower the arm, then rest until 5.0 s, so that the loop joins up.

Values are contraction commands. A swing or twist turns linearly with its command (angle =
command x its limit); the elbow is a bend (the law of cosines), so its command is computed
from the wanted angle.
''', [
    'raise and hold the left arm: out to the side, a little forward, turned outward',
    ('deltoid_l', hold(0, 0.8, 3.4, 4.4, lin(100, 170), 5)),
    ('anterior_deltoid_l', hold(0, 0.8, 3.4, 4.4, lin(20, 170), 5)),
    ('infraspinatus_l', hold(0, 0.8, 3.4, 4.4, lin(80, 90), 5)),
    ('biceps_l', [(0, 0), (0.8, E90), (1, E90), (1.2, c('elbow', 70)), (1.6, c('elbow', 110)), (2, c('elbow', 70)),
                  (2.4, c('elbow', 110)), (2.8, c('elbow', 70)), (3.2, c('elbow', 110)), (3.4, E90), (4.4, 0), (5, 0)]),
    'the wave: the forearm turns the palm to and fro',
    ('pronator_teres_l', wave_pron),
    ('supinator_l', wave_sup),
    ('flexor_carpi_radialis_l', [(0, 0), (1, 0), (1.2, 0.8), (1.6, 0), (2, 0.8), (2.4, 0), (2.8, 0.8), (3.2, 0), (5, 0)]),
    ('flexor_carpi_ulnaris_l', [(0, 0), (1.2, 0), (1.6, 0.6), (2, 0), (2.4, 0.6), (2.8, 0), (3.2, 0.6), (3.4, 0), (5, 0)]),
    'the head turns a little toward the hand',
    ('obliquus_capitis_l', hold(0, 0.8, 3.4, 4.4, lin(15, 40), 5)),
])

# ------------------------------------------------------------------ bicep_curl
E45, E180 = c('elbow', 45), c('elbow', 180)
curl = []
for s in 'lr':
    curl += [f'{"left" if s == "l" else "right"} arm',
             (f'biceps_{s}', [(0, 0), (1, E45), (1.3, E45), (2.3, 0), (2.8, 0)]),
             (f'triceps_{s}', [(0, E180), (0.3, 0), (2.1, 0), (2.5, E180), (2.8, E180)]),
             (f'supinator_{s}', [(0, 0), (1, lin(40, 85)), (1.3, lin(40, 85)), (2.3, 0), (2.8, 0)]),
             (f'wrist_flexors_{s}', [(0, 0), (1, 0), (1.2, lin(20, 80)), (1.4, lin(20, 80)), (1.8, 0), (2.8, 0)])]
write(f'{OUT}/bicep_curl.xml', 'bicep_curl', 2.8, True, f'''
sinew clip for models/human.xml: both arms curl together, like lifting dumbbells; loops every 2.8 s.

0.0-1.0 s  curl up: biceps to 135 deg of elbow flexion (angle 45, command {E45}), the forearms
           turning palm-up on the way (supination 40 deg, supinator {lin(40, 85)}); the triceps
           lets go of the straight bottom position at the same time.
1.0-1.3 s  squeeze at the top, the wrists curling in 20 deg (wrist_flexors {lin(20, 80)}).
1.3-2.3 s  lower slowly (the eccentric half of the lift).
2.1-2.8 s  the triceps straightens the elbows fully (180 deg, {E180}) at the bottom; the loop closes there.
The upper arms stay still at the sides, as in a strict curl.
''', curl)

# ------------------------------------------------------------------ kick
write(f'{OUT}/kick.xml', 'kick', 2.2, False, f'''
sinew clip for models/human.xml: a front kick with the right leg, played once (not looping).

0.0-0.5 s   wind-up: the knee cocks to 85 deg (hamstrings {c('knee', 85)}), the thigh comes forward
            25 deg (iliopsoas {lin(25, 120)}), the toes point (ankle 135, gastrocnemius
            {c('ankle', 135)}) and the arms lift out to the sides (45 and 30 deg of abduction).
0.5-0.8 s   strike: the hip snaps forward to 85 deg of flexion ({lin(85, 120)}) while the hamstrings
            let go and the quadriceps lock the knee straight; the trunk curls 10 deg into the
            kick and turns 10 deg toward it.
0.8-1.0 s   follow-through, leg extended at about hip height.
1.0-1.9 s   the leg and arms come back down. Rest from 1.9 s to 2.2 s.
''', [
    'kicking (right) leg: wind-up 0-0.5 s, strike 0.5-0.8 s, follow-through to 1.0 s, return by 1.9 s',
    ('hamstrings_r', [(0, 0), (0.5, c('knee', 85)), (0.55, c('knee', 85)), (0.75, 0)]),
    ('iliopsoas_r', [(0, 0), (0.35, lin(25, 120)), (0.5, lin(25, 120)), (0.8, lin(85, 120)), (1, lin(85, 120)), (1.7, 0)]),
    ('quadriceps_r', [(0, 0), (0.55, 0), (0.8, 1), (1, 1), (1.6, 0)]),
    ('gastrocnemius_r', [(0, 0), (0.2, 0), (0.5, c('ankle', 135)), (0.8, c('ankle', 145)), (1.1, c('ankle', 145)), (1.7, 0)]),
    'the trunk curls slightly into the strike and turns toward the kicking side',
    ('rectus_abdominis', [(0, 0), (0.5, 0), (0.8, lin(10, 50)), (1.1, lin(10, 50)), (1.8, 0)]),
    ('external_oblique_l', [(0, 0), (0.5, 0), (0.8, lin(10, 35)), (1.1, lin(10, 35)), (1.8, 0)]),
    'arms out to the sides for balance',
    ('deltoid_l', hold(0, 0.4, 1.2, 1.9, lin(45, 170))),
    ('deltoid_r', hold(0, 0.4, 1.2, 1.9, lin(30, 170))),
])

# ------------------------------------------------------------------ march
H75, K105, A115, E120 = lin(75, 120), c('knee', 105), c('ankle', 115), c('elbow', 120)
SF, SB = lin(35, 170), lin(20, 50)
def march_side(leg, arm, t):
    lift = [(t, 0), (t + 0.25, 1), (t + 0.35, 1), (t + 0.6, 0)]
    def keys(v):
        k = [(x, y * v) for x, y in lift]
        if t > 0: k = [(0, 0)] + k
        else: k = k + [(1.2, 0)]
        return k
    return [
        (f'iliopsoas_{leg}', keys(H75)), (f'hamstrings_{leg}', keys(K105)), (f'gastrocnemius_{leg}', keys(A115)),
        (f'anterior_deltoid_{arm}', keys(SF)), (f'biceps_{arm}', keys(E120)),
        (f'latissimus_{leg}', keys(SB)),
    ]
write(f'{OUT}/march.xml', 'march', 1.2, True, f'''
sinew clip for models/human.xml: marching in place, 100 steps a minute; loops every 1.2 s.

Each leg in turn lifts its knee: hip flexion 75 deg (iliopsoas {H75}), knee flexed to 105 deg so
that the shin hangs vertically under the knee ({K105}), toes pointing slightly down (ankle 115,
{A115}). The opposite arm swings forward 35 deg (anterior_deltoid {SF}) with the elbow bent to
120 deg ({E120}), while the arm on the lifting leg's side swings back 20 deg (latissimus {SB}):
the shoulder's flexion is a swing, which turns both ways from the hanging arm. Each lift takes
0.6 s (up 0.25, hold 0.1, down 0.25); the left leg leads, the right follows at 0.6 s.
The standing leg stays where it is (roots never move), which is what marching in place looks like.
''', ['left knee up, right arm forward and left arm back from 0 s'] + march_side('l', 'r', 0.0) +
     ['right knee up, left arm forward and right arm back from 0.6 s'] + march_side('r', 'l', 0.6))

# ------------------------------------------------------------------ squat
HS, KS, AS = lin(100, 120), c('knee', 60), c('ankle', 87)
LS, TS, SS = lin(20, 50), lin(15, 30), lin(125, 170)
sq = lambda v: [(0, 0), (0.3, 0), (1.3, v), (1.7, v), (2.7, 0), (3.2, 0)]
write(f'{OUT}/squat.xml', 'squat', 3.2, True, f'''
sinew clip for models/human.xml: a bodyweight squat, looping every 3.2 s.

0.3-1.3 s  down: hips flex 100 deg (iliopsoas {HS}), knees flex to 60 deg (hamstrings {KS}),
           ankles dorsiflex 15 deg (angle 87, tibialis_anterior {AS}) so that the feet keep their
           rest pitch (flat), the trunk leans forward 35 deg (lumbar 20, rectus_abdominis {LS};
           thoracic 15, obliques {TS}) and the arms reach forward (shoulder flexion 125 deg,
           anterior_deltoid {SS}: 35 deg more than horizontal makes up for the lean, so the arms
           end up level).
1.3-1.7 s  hold at the bottom.   1.7-2.7 s  stand back up.   2.7-3.2 s  stand.

sinew's model is kinematic and roots never move: the pelvis stays where it is and the legs
fold up beneath it (the feet rise off y = 0), so the shape is a squat but the body does not sink.
''', ['legs: hips and knees fold, ankles dorsiflex (same commands on both sides)',
      ('iliopsoas_l', sq(HS)), ('hamstrings_l', sq(KS)), ('tibialis_anterior_l', sq(AS)),
      ('iliopsoas_r', sq(HS)), ('hamstrings_r', sq(KS)), ('tibialis_anterior_r', sq(AS)),
      'trunk leans forward over the thighs',
      ('rectus_abdominis', sq(LS)), ('obliques', sq(TS)),
      'arms reach forward, level, for balance; elbows straight',
      ('anterior_deltoid_l', sq(SS)), ('anterior_deltoid_r', sq(SS)),
      ('triceps_l', sq(c('elbow', 180))), ('triceps_r', sq(c('elbow', 180)))])

# ------------------------------------------------------------------ look_around
T = 0.875  # both turns at 0.875 of 40 deg: 35 + 35 = 70 deg
write(f'{OUT}/look_around.xml', 'look_around', 5, True, f'''
sinew clip for models/human.xml: the head turns to look left, then right; loops every 5 s.

0.0-1.0 s  turn left 70 deg: the neck turns 35 (sternocleidomastoid_r, {T} of its 40) and the
           head 35 more at the atlas (obliquus_capitis_l, {T}); the chest follows 10 deg
           (external_oblique_r {lin(10, 35)}) and the head tips up 10 deg to look.
1.0-1.6 s  hold.   1.6-3.0 s  turn through the middle to 70 deg right (the other side's muscles).
3.0-3.6 s  hold.   3.6-4.6 s  back to the front; rest to 5.0 s.
''', ['to the left, 0-1.6 s',
      ('sternocleidomastoid_r', [(0, 0), (1, T), (1.6, T), (2.3, 0), (5, 0)]),
      ('obliquus_capitis_l', [(0, 0), (1, T), (1.6, T), (2.3, 0), (5, 0)]),
      ('external_oblique_r', [(0, 0), (1, lin(10, 35)), (1.6, lin(10, 35)), (2.3, 0), (5, 0)]),
      'to the right, 1.6-4.6 s',
      ('sternocleidomastoid_l', [(0, 0), (2.3, 0), (3, T), (3.6, T), (4.6, 0), (5, 0)]),
      ('obliquus_capitis_r', [(0, 0), (2.3, 0), (3, T), (3.6, T), (4.6, 0), (5, 0)]),
      ('external_oblique_l', [(0, 0), (2.3, 0), (3, lin(10, 35)), (3.6, lin(10, 35)), (4.6, 0), (5, 0)]),
      'a look up while turned to either side',
      ('semispinalis_capitis', [(0, 0), (1, 0.5), (1.6, 0.5), (2.3, 0), (3, 0.5), (3.6, 0.5), (4.6, 0), (5, 0)])])

# ------------------------------------------------------------------ throw
write(f'{OUT}/throw.xml', 'throw', 2.4, False, f'''
sinew clip for models/human.xml: an overarm throw with the right arm, played once.

0.0-0.6 s  wind-up: the right arm goes out to the side (abduction 90, deltoid_r {lin(90, 170)}),
           the elbow bends to 90 ({E90}) and the shoulder turns outward 85 deg (infraspinatus_r
           {lin(85, 90)}), cocking the hand back behind the head; the trunk turns 35 deg to the right
           (external_oblique_l {lin(25, 35)}: 25 thoracic; multifidus_l {lin(10, 15)}: 10 lumbar),
           the left arm points forward (anterior_deltoid_l {lin(80, 170)}) and the left knee lifts.
0.6-0.85 s throw: the trunk whips 45 deg the other way (to 10 left of front) and bends forward,
           the shoulder turns inward 60 deg (subscapularis_r {lin(60, 70)}) and swings the arm
           forward (flexion 70, anterior_deltoid_r {lin(70, 170)}, as the abduction falls to 50), the elbow straightens (triceps_r) and the wrist snaps
           (wrist_flexors_r); the left arm pulls down and back (latissimus_l).
0.85-1.4 s follow-through: the arm comes down and across the body (pectoralis_r {lin(30, 45)}).
1.4-2.4 s  back to standing.
''', ['throwing (right) arm',
      ('deltoid_r', [(0, 0), (0.5, lin(90, 170)), (0.65, lin(90, 170)), (0.85, lin(50, 170)), (1.2, lin(15, 170)), (1.9, 0)]),
      ('infraspinatus_r', [(0, 0), (0.6, lin(85, 90)), (0.65, lin(85, 90)), (0.8, 0)]),
      ('subscapularis_r', [(0, 0), (0.65, 0), (0.85, lin(60, 70)), (1.2, lin(60, 70)), (1.9, 0)]),
      ('anterior_deltoid_r', [(0, 0), (0.65, 0), (0.85, lin(70, 170)), (1.2, lin(50, 170)), (1.9, 0)]),
      ('pectoralis_r', [(0, 0), (0.8, 0), (1.2, lin(30, 45)), (1.4, lin(30, 45)), (2, 0)]),
      ('biceps_r', [(0, 0), (0.5, E90), (0.65, E90), (0.8, 0)]),
      ('triceps_r', [(0, 0), (0.65, 0), (0.85, 1), (1.1, 1), (1.5, 0)]),
      ('wrist_extensors_r', [(0, 0), (0.5, lin(40, 70)), (0.7, lin(40, 70)), (0.85, 0)]),
      ('wrist_flexors_r', [(0, 0), (0.7, 0), (0.9, lin(50, 80)), (1.1, lin(50, 80)), (1.6, 0)]),
      'trunk: turn back to the right, then whip through to the left and bend into the throw',
      ('external_oblique_l', [(0, 0), (0.6, lin(25, 35)), (0.65, lin(25, 35)), (0.8, 0)]),
      ('multifidus_l', [(0, 0), (0.6, lin(10, 15)), (0.65, lin(10, 15)), (0.8, 0)]),
      ('external_oblique_r', [(0, 0), (0.65, 0), (0.9, lin(10, 35)), (1.3, lin(10, 35)), (2, 0)]),
      ('rectus_abdominis', [(0, 0), (0.65, 0), (0.9, lin(20, 50)), (1.3, lin(20, 50)), (2, 0)]),
      ('iliocostalis_l', [(0, 0), (0.5, lin(10, 20)), (0.65, lin(10, 20)), (0.85, 0)]),
      'the head keeps looking at the target: it turns against the trunk',
      ('sternocleidomastoid_r', [(0, 0), (0.6, lin(30, 40)), (0.65, lin(30, 40)), (0.85, 0)]),
      ('sternocleidomastoid_l', [(0, 0), (0.65, 0), (0.9, lin(10, 40)), (1.3, lin(10, 40)), (2, 0)]),
      'the left arm points at the target, then pulls down and back',
      ('anterior_deltoid_l', [(0, 0), (0.5, lin(80, 170)), (0.65, lin(80, 170)), (0.9, 0)]),
      ('latissimus_l', [(0, 0), (0.65, 0), (0.9, lin(30, 50)), (1.2, lin(30, 50)), (1.9, 0)]),
      'legs: the left knee lifts in the wind-up and steps down into the throw',
      ('iliopsoas_l', [(0, 0), (0.5, lin(45, 120)), (0.6, lin(45, 120)), (0.85, lin(15, 120)), (1.3, lin(15, 120)), (2, 0)]),
      ('hamstrings_l', [(0, 0), (0.5, c('knee', 120)), (0.6, c('knee', 120)), (0.85, c('knee', 165)), (1.3, c('knee', 165)), (2, 0)]),
      ('hamstrings_r', [(0, 0), (0.5, c('knee', 160)), (0.7, c('knee', 160)), (1.0, 0)])])
