# Injury thresholds and tolerance tables used by legsim's injury layer (src/injury).
# SI units (N, N m, Pa, rad, s). Each value carries its source; "placeholder" marks values without
# one. The library embeds this file at build time; pass another file with the same layout to override.
format_version: 1

# Bone tissue failure values (model-spec.md section 3, thesis Table 4.1; von Mises yield).
# crush_principal: limit on the largest principal stress magnitude in crush regions; taken equal to
#   the cortical yield (the thesis compared the first principal stress with yield; model-spec 10).
# crush_pressure: limit on the pressure; yield / 3, the pressure in uniaxial compression at yield
#   (derived, placeholder until a measured crush pressure is found).
# trabecular_crush_principal / _pressure: the same for the solids, from the trabecular yield.
# The talus's and calcaneus's trabecular bone crushes at 2.61 MPa (Follet H. et al. 2007,
# J Biomech 40:2174-2183, calcaneal cancellous bone; the talus takes the same value), as in the
# leg model's data (data/legmodel/leg-model.yaml, bones.trabecular). The fibula has no trabecular
# solids: its trabecular values repeat the cortical ones so that a solid there is judged like the
# bone it belongs to.
# fracture_from: the elements that can make the bone's fracture (the others are still assessed and
# reported); [] reports the bone without judging it. The distal femur is not judged: it is the
# rig's load introduction, outside the model's purpose (the below-knee leg, model-spec section 1).
# The knee pad bears on its cortex directly (the model has no knee skin, patella or capsule to
# spread the load) and its core is the thesis's 13 MPa trabecular bone, so the 1.5 mm cortex
# bends as a ring squeezed between the pad and the tibial plateau: in uva-5d (level 0) -s3 passed
# 120 MPa over 53 % of the medial condyle's area at 49.3 ms, after the tarsal fractures; at 52 ms
# 2.8 kN of the plateau's 2.9 kN sat on two condyle nodes (docs/validation.md).
bones:
  femur:     {cortical_yield: 120.0e6, trabecular_yield: 35.0e6, crush_principal: 120.0e6, crush_pressure: 40.0e6,
              trabecular_crush_principal: 35.0e6, trabecular_crush_pressure: 11.67e6,
              fracture_from: []}
  tibia:     {cortical_yield: 196.5e6, trabecular_yield: 30.0e6, crush_principal: 196.5e6, crush_pressure: 65.5e6,
              trabecular_crush_principal: 30.0e6, trabecular_crush_pressure: 10.0e6,
              fracture_from: [shells, solids]}
  fibula:    {cortical_yield: 196.5e6, trabecular_yield: 196.5e6, crush_principal: 196.5e6, crush_pressure: 65.5e6,
              trabecular_crush_principal: 196.5e6, trabecular_crush_pressure: 65.5e6,
              fracture_from: [shells, solids]}
  talus:     {cortical_yield: 120.0e6, trabecular_yield: 2.61e6, crush_principal: 120.0e6, crush_pressure: 40.0e6,
              trabecular_crush_principal: 2.61e6, trabecular_crush_pressure: 0.87e6,
              fracture_from: [solids]}
  calcaneus: {cortical_yield: 120.0e6, trabecular_yield: 2.61e6, crush_principal: 120.0e6, crush_pressure: 40.0e6,
              trabecular_crush_principal: 2.61e6, trabecular_crush_pressure: 0.87e6,
              fracture_from: [solids]}

# fracture_from (per bone above): which of a bone's elements can make its fracture. The talus's and
# calcaneus's cortex is a 0.10 mm skin, thinned in calibration so that their trabecular core
# carries and crushes (data/anatomy/anatomy.yaml); its stresses follow the core's crush and say
# nothing of the bone's own: in uva-3a, whose test left the leg uninjured, the talar dome's cortex
# is past its crush limits over 95-100 % of its area. Their crush is judged by the trabecular
# solids; the shells are still assessed and reported (legsim choice, docs/injury.md).
#
# How much of a region must be past its criterion before the region counts as fractured: a share of
# its shells' area or of its solids' volume, whichever is reached first (0: any one element, the
# element-peak criterion). A fracture is a crack across the bone or the collapse of a part of it,
# not one element past its limit: a single element's peak follows the mesh (a contact's edge, a
# distorted hexahedron) and fired at 1.3 kN of uva-5d's 4.9 kN. In the spirit of judging a
# fracture by a contiguous group of failed elements (Keyak et al. 1998, J Biomech 31:125-133) and
# injury by the volume past a strain (CSDM, Takhounts et al. 2003, Stapp Car Crash J 47), the share
# here is calibrated on the two UVa tests with outcomes: uva-3a (no injury) leaves at most 22 % of a
# tarsal region's trabecular volume past its limit, uva-5d (calcaneus and talus fractured) 72-99 %
# of the talar and calcaneal bodies' (level 0, docs/validation.md). Half lies well between them.
fracture_extent: {shell_area_fraction: 0.5, solid_volume_fraction: 0.5,
                  source: "legsim calibration on uva-3a and uva-5d (docs/validation.md)"}

# Failure mode per anatomical region (model-spec.md section 10): shear regions are judged by von Mises
# against yield, crush regions by the principal stress and the pressure. A region is matched by its
# name containing one of the words; otherwise by bone (crush_bones), otherwise shear.
region_modes:
  shear_words: [diaphysis, shaft, malleolus, malleoli]
  crush_words: [pilon, plafond, plateau, condyle, epiphysis, dome, facet]
  crush_bones: [talus, calcaneus]

# Tibia Index, Mertz / SAE J1727, Hybrid III critical values (injury-criteria.md).
tibia_index:
  female05: {F_c: 22.9e3, M_c: 115.0}
  male50:   {F_c: 35.9e3, M_c: 225.0}
  male95:   {F_c: 44.2e3, M_c: 307.0}
  cfc: 600   # SAE J211-1 class for forces and moments

# Revised Tibia Index, Kuppa et al. ESV 2001 paper 2001-06-0160: 50th male 12 kN, 240 N m (25 % risk).
# female05 and male95: scaled by the same ratios as the TI critical values above (derived, placeholder
# until the scaled values of the paper are checked).
revised_tibia_index:
  female05: {F_c: 7.655e3, M_c: 122.7}
  male50:   {F_c: 12.0e3, M_c: 240.0}
  male95:   {F_c: 14.774e3, M_c: 327.5}

# Kuppa et al. 2001 risk curves (as quoted in injury-criteria.md; formulas from a secondary source).
# leg: P = 1 - exp(-exp((ln RTI - mu) / sigma)); ankle/foot: P = 1 / (1 + exp(b0 - b1 F[kN])).
kuppa:
  leg_rti:     {mu: 0.2468, sigma: 0.2728}
  ankle_force: {b0: 4.572, b1: 0.670}

# Euro NCAP lower-leg sliding scales (injury-criteria.md): good limit, two intermediate, poor limit.
euro_ncap:
  tibia_index:       [0.4, 0.7, 1.0, 1.3]
  tibia_compression: [2.0e3, 4.0e3, 6.0e3, 8.0e3]   # N; 8 kN about 10 % fracture risk (EEVC)

# Tolerances compared with channels; angles in rad, moments N m, forces N.
# hold: time the value must stay above the limit to count (Cappon 1999 triggers: 1 ms).
# Channel sign conventions: tibia_Fz compression positive; ankle_dorsiflexion positive = dorsiflexion;
# ankle_eversion positive = eversion (negative = inversion).
tolerances:
  - {name: tibia compression at fracture (Kitagawa 1998, with Achilles preload), channel: tibia_Fz, limit: 7645.0, sign: 1, hold: 0.0}
  - {name: tibia compression fracture trigger (Cappon 1999), channel: tibia_Fz, limit: 7800.0, sign: 1, hold: 0.001}
  - {name: axial force 50 % risk, 50th male (Bailey et al. 2019), channel: tibia_Fz, limit: 8070.0, sign: 1, hold: 0.0}
  - {name: plantar force 50 % injury (Klopp, UVa), channel: footplate_Fz, limit: 9300.0, sign: 1, hold: 0.0}
  - {name: dorsiflexion dynamic (Portier 1997), channel: ankle_dorsiflexion, limit: 0.5236, sign: 1, hold: 0.0}
  - {name: dorsiflexion static / trigger (Begeman 1990; Cappon 1999), channel: ankle_dorsiflexion, limit: 0.7854, sign: 1, hold: 0.001}
  - {name: eversion (Parenteau 1998, mean), channel: ankle_eversion, limit: 0.5655, sign: 1, hold: 0.0}
  - {name: inversion (Parenteau 1998, mean), channel: ankle_eversion, limit: 0.5986, sign: -1, hold: 0.0}
  - {name: inversion/eversion dynamic (Begeman 1993), channel: ankle_eversion, limit: 1.0472, sign: 0, hold: 0.0}
  - {name: dorsiflexion moment dynamic (Portier 1997), channel: ankle_dorsiflexion_moment, limit: 60.0, sign: 1, hold: 0.0}
  - {name: eversion moment (Parenteau 1998, mean), channel: ankle_eversion_moment, limit: 48.1, sign: 1, hold: 0.0}
  - {name: inversion moment (Parenteau 1998, mean), channel: ankle_eversion_moment, limit: 34.1, sign: -1, hold: 0.0}
  - {name: tibia torque trigger (Cappon 1999), channel: tibia_Mz, limit: 60.0, sign: 0, hold: 0.001}
  - {name: Achilles tendon strength, lower bound (Yamada 1970), channel: achilles_F, limit: 1600.0, sign: 1, hold: 0.0}
# sign: 1 the positive value is compared, -1 the negative value (its magnitude), 0 the absolute value.

# Load paths: which named node sets (summary.json "node_sets" or InjuryOptions) take part.
load_paths:
  axial_share: {tibia: tibia_plafond, fibula: fibula_malleolus_facet}   # distal tibia vs fibula
  centre_of_pressure: [talar_dome, calcaneus_posterior_facet]
  axial_direction: [0.0, 0.0, 1.0]   # z along the tibia, distally (model-spec axes)
