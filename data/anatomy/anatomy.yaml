# Parameters of the generated lower leg (legsim anatomy layer).
# Units in this file: mm and deg (converted to SI when loaded); mass g; inertia 1e-6 kg m^2.
# Every value has its source; "placeholder" marks a value without one.
# OpenSim gait2392 credit (CC BY 3.0): Delp S.L., Loan J.P., Hoy M.G., Zajac F.E., Topp E.L.,
# Rosen J.M., Thelen D.G., Anderson F.C., Seth A.; OpenSim gait2392 model.

# ANSUR II percentiles (US Army 2012; Gordon et al. NATICK/TR-15/007, public release), mm.
# tibia_length_proxy = tibiale height - lateral malleolus height.
ansur:
  columns: [female_p5, female_p50, male_p5, male_p50, male_p95]
  stature: [1525, 1626, 1648, 1755, 1870]
  foot_length: [226, 246, 250, 271, 293]
  foot_breadth: [85, 93, 94, 102, 111]
  ball_of_foot_length: [167, 182, 184, 201, 218]
  heel_breadth: [60, 67, 64, 72, 82]
  bimalleolar_breadth_over_skin: [61, 67, 68, 75, 81]
  lateral_malleolus_height: [54, 63, 64, 73, 83]
  tibiale_height: [399, 437, 426, 468, 513]
  tibia_length_proxy: [338, 374, 357, 394, 437]

# Least-squares fits against stature S (mm), ANSUR II (reference/anatomy.md). Women's breadths
# have no fit there: the men's slopes are used for them (placeholder).
stature_fits:
  male:
    foot_length: [30.1, 0.1373]
    tibiale_height: [-119.1, 0.3344]
    bimalleolar_breadth_over_skin: [22.3, 0.0299]
    foot_breadth: [41.5, 0.0344]
  female:
    foot_length: [18.5, 0.1399]
    tibiale_height: [-103.6, 0.3325]
    bimalleolar_breadth_over_skin: [22.3, 0.0299]
    foot_breadth: [41.5, 0.0344]

# Scale groups: each parameter scales with the ratio of one ANSUR dimension between the preset
# and male50 (lengths and breadths separately, as ANSUR shows one factor is not adequate).
scale_groups:
  leg_length: tibia_length_proxy
  leg_breadth: bimalleolar_breadth_over_skin
  foot_length: foot_length
  foot_breadth: foot_breadth
  foot_height: lateral_malleolus_height

presets:
  female05: {column: female_p5, sex: female}
  male50: {column: male_p50, sex: male}
  male95: {column: male_p95, sex: male}

# Base values: 50th-percentile male. [value, unit, scale group or none, source]
parameters:
  # --- whole foot (skin) ---
  foot_length: [271, mm, foot_length, "ANSUR II male p50"]
  ball_of_foot_length: [201, mm, foot_length, "ANSUR II male p50"]
  foot_breadth: [102, mm, foot_breadth, "ANSUR II male p50"]
  heel_soft_tissue_posterior: [6, mm, none, "placeholder"]
  toe_soft_tissue_anterior: [4, mm, none, "placeholder"]
  heel_pad_thickness: [20, mm, none, "Uzel et al. 2006, unloaded heel pad 20 +/- 2 mm"]
  thesis_cg_origin_x: [12, mm, foot_length, "placeholder: the thesis Table C.2 heel origin, read as this far anterior of the calcaneus's posterior-most point (balances the three forefoot CG errors, docs/anatomy.md)"]
  forefoot_pad_thickness: [11, mm, none, "placeholder (thinner than the heel pad)"]
  heel_wrap_height: [40, mm, foot_height, "placeholder (heel flesh rises round the calcaneus to about its mid-height)"]
  midfoot_sole_thickness: [15, mm, none, "placeholder (sole under the arch, clear of the raised tarsals)"]
  toe_sole_thickness: [20, mm, none, "placeholder (reaches the underside of the toe block)"]
  sole_min_thickness: [5, mm, none, "placeholder (thinnest flesh, at the footprint's edges)"]
  talus_dome_edge_nodes: [2, "-", none, "mesher: 2 (default since the stop of docs/validation.md 'Fully integrated crushable bone') moves the corners of the dome's quarter of the section onto the edges of the dome's flat and spreads its nodes evenly between them (body.hpp edge_corners); 1 puts a node on each edge instead, leaving a narrow strip of shells between each edge and the corner; 0 spaces the section uniformly in angle, and the level-0 dome then bears on the middle 15 mm of its breadth against 21 mm at level 1 (female05: nodes within 1.25 mm of the plafond). With talus_subtalar_edge_corners, the level-0 talus no longer drifts in the clamping (uva-5d eversion at 30 ms 0.009 rad against 0.030 with both off; level 1 0.003), which set the older calibration (docs/validation.md)"]
  talus_subtalar_edge_corners: [1, "-", none, "mesher: 1 (default, with talus_dome_edge_nodes 2) moves the corners of the talus's plantar (subtalar) quarter onto the edges of the face the calcaneal facet cuts, as talus_dome_edge_nodes 2 does on the dome (needs that option at 0 or 2); 0 leaves them at uniform angles. The face's nodes rise by their faces' chord sag where the ridge fades (generate.cpp relieve_concave_height: the calcaneus-talus gap was 0.84-0.89 mm at level 0 without)"]
  plantar_min_layers: [3, "-", none, "placeholder (mesher): fewest hex layers through the plantar flesh at any level (two per level otherwise). With two at level 0 (the heel pad 10-20 mm per layer), trl-lateral-4 on the curved subtalar facet kept 15.5 % of its internal energy as hourglass energy, in the heel flesh under the impactor's end; with three, 7.8 % (0.35 mm tarsal cortex; 10.2 % on the calibrated 0.15 mm; docs/validation.md)"]
  plantar_smoothing: [8, "-", none, "placeholder (mesher): Jacobi steps on the free plantar tops at level 0 (times 4 per level: the same diffusion length); with 4, the heel cup beside the calcaneus's front kept 1-3 tops past the 15 deg warping limit on male50 and male95 level 0 with the curved subtalar facet"]
  dorsal_soft_tissue_thickness: [5, mm, none, "placeholder (dorsal skin and soft tissue over the tarsals, metatarsals and toes, a few mm; reference/anatomy.md gives no value)"]
  dorsal_envelope_slope: [0.5, "-", none, "placeholder (mesher): steepest underside of the dorsal flesh beside the bones, where it comes down to the plantar flesh"]
  dorsal_bone_slope: [0.5, "-", none, "placeholder (mesher): steepest dorsal underside between two columns over a bone; 1.2 would follow the metatarsal tops (descending at about 0.8) but warped 2-4 times as many elements (measured before the flesh untwist)"]
  dorsal_clearance_leg: [3, mm, none, "placeholder (mesher): the dorsal flesh starts this far in front of the tibia and fibula"]
  flesh_top_max_move: [3, mm, none, "placeholder (mesher): the most the flesh top placement moves a top from its relieved height, down or (where its faces stay clear of the bones) up, to bring the top faces within the 15 deg warping limit (unbounded lowering collapsed the heel cup)"]
  dorsal_smoothing: [16, "-", none, "placeholder (mesher): Jacobi steps on the free dorsal underside at level 0 (times 4 per level: the same diffusion length)"]
  # --- ankle ---
  ankle_axis_x: [48.8, mm, foot_length, "OpenSim gait2392: calcaneus frame 48.77 mm behind the ankle centre"]
  ankle_axis_above_calcaneus: [51.8, mm, foot_height, "OpenSim gait2392: calcaneus frame 41.95 mm below the ankle centre, the lowest foot.vtp point of the calcaneus 9.8 mm below that frame"]
  ankle_axis_frontal_inclination: [10, deg, none, "OpenSim gait2392 ankle axis, lateral end lower (reference/anatomy.md)"]
  ankle_axis_transverse_inclination: [6, deg, none, "OpenSim gait2392 ankle axis, lateral end posterior (reference/anatomy.md)"]
  malleolar_spacing: [64.5, mm, leg_breadth, "Keast et al. 2023 tibia-fibula mean shape, bony malleolar spacing"]
  medial_malleolus_below_plafond: [11, mm, leg_length, "placeholder"]
  # --- talus ---
  talar_dome_radius: [19.5, mm, foot_length, "BioMed Res Int 2019 8634159: mean of the four sagittal radii 19.2/18.8/17.0/22.8 mm"]
  trochlea_length: [29.6, mm, foot_length, "Natl J Clin Anat 2018 (160 dry tali)"]
  trochlea_breadth_anterior: [31.0, mm, foot_breadth, "Natl J Clin Anat 2018"]
  trochlea_breadth_posterior: [21.4, mm, foot_breadth, "Natl J Clin Anat 2018"]
  talus_length: [52, mm, foot_length, "placeholder (display mesh about 45 mm without the head)"]
  talus_height: [30, mm, foot_length, "placeholder (coarse display mesh, reference/anatomy.md); scales with the talus length and dome radius (foot length) so that the bone keeps its proportions (and its mesh quality for female05)"]
  talus_head_radius: [15, mm, foot_breadth, "placeholder"]
  talus_neck_medial_shift: [4, mm, foot_breadth, "OpenSim gait2392 talus.vtp: the head's lateral edge 7 mm medial of the body's, its medial edge unchanged (centre moves half that)"]
  # --- subtalar joint (posterior facet) ---
  # The facet can be a convex ridge on the calcaneus, the talus concave on it at the gap. The flat
  # plane lets the talus spin and slide medially on the calcaneus (docs/validation.md,
  # Calibration); the ridge resists that.
  subtalar_facet_bend: [40, deg, none, "anatomical value, Foot Ankle Int 1996;17(12):751-757 (Components of the posterior calcaneal facet): its posteromedial portion lies almost in the transverse plane, at about 40 deg to its anterolateral portion; spread evenly over the talus's breadth at the ankle axis. 0 gives a flat plane, on which the talus spins out at level 0 but not at level 1 (uva-5d 72 % apart; docs/validation.md, Where uva-5d's levels part). The crest runs along the foot's long axis: along the subtalar axis, 23 deg medial of it in plan (Inman 1976), the generated talus's head would hang 9 mm low laterally"]
  # --- calcaneus ---
  calcaneus_length: [77, mm, foot_length, "OpenSim gait2392 foot.vtp: posterior-most point 9.8 mm behind the calcaneus frame to the cuboid step at about 67 mm"]
  calcaneus_height: [49, mm, foot_height, "OpenSim gait2392 foot.vtp: 48.9 mm at 16-24 mm (z -39.1 to +9.8 mm)"]
  calcaneus_width: [41, mm, foot_breadth, "OpenSim gait2392 foot.vtp: 40.9 mm at 20-28 mm (y -26.1 to +14.8 mm)"]
  sustentaculum_projection: [9, mm, foot_height, "OpenSim gait2392 foot.vtp: medial edge y = -29.8 mm 30-50 mm anterior of the frame origin in the upper third, against -22 to -24 mm below it; scales with the calcaneus height (foot height)"]
  calcaneus_plantar_fillet: [3, mm, foot_height, "placeholder (mesher): the plantar face turns up into the sides over a C1 fillet this wide in the section's height (a crease there, running across the flesh grid, twisted the flesh tops on it to 34 deg warping; 4 mm reached the middle of the heel-pad face)"]
  calcaneus_facet_rim_fillet: [1, mm, foot_height, "placeholder (mesher): the subtalar facet's cut meets the calcaneus's sides over a C1 fillet this wide, below the cut (away from the talus)"]
  sustentaculum_core_shift: [0.3, "-", none, "placeholder (mesher): fraction of the shelf projection by which the calcaneus O-grid core moves medially under the shelf, so the ring layers there stay within the 60 deg skew limit"]
  # --- forefoot bones (OpenSim gait2392 foot.vtp, read in its calcaneus frame, whose posterior-most
  # calcaneus point is 9.8 mm behind its origin: x values below are from that point) ---
  tarsometatarsal_x: [138, mm, foot_length, "OpenSim gait2392 foot.vtp: the fifth metatarsal tuberosity bulge starts 128 mm anterior of the frame origin (+9.8 mm)"]
  tarsal_breadth: [76, mm, foot_breadth, "OpenSim gait2392 foot.vtp: 75-77 mm across at 80-104 mm (navicular tuberosity to cuboid)"]
  tarsal_height: [32, mm, foot_height, "OpenSim gait2392 foot.vtp: 30-33 mm dorsal-plantar at 80-120 mm"]
  tarsal_front_height_ratio: [0.7, "-", none, "placeholder (dorsum sloping down to the tarsometatarsal line)"]
  arch_clearance: [13, mm, foot_height, "OpenSim gait2392 foot.vtp: the tarsals 12-17 mm above the lowest calcaneus and metatarsal head points (the medial arch)"]
  metatarsal_head_breadth: [72, mm, foot_breadth, "OpenSim gait2392 foot.vtp: first head medial edge y = -38 mm, fifth head lateral edge +34 mm"]
  metatarsal_base_breadth: [56, mm, foot_breadth, "placeholder (bases narrower than the heads: a fan; foot.vtp shows 75 mm with the fifth tuberosity)"]
  toe_breadth_ratio: [0.9, "-", none, "placeholder (the toes at their roots span 0.9 of the metatarsal head breadth, lateral edges in line)"]
  # --- tibia ---
  tibia_length: [390, mm, leg_length, "thesis Table 5.1 (plateau centre to medial malleolus tip here)"]
  tibial_plateau_width: [76.4, mm, leg_breadth, "PMC9703208 Table 5 (CT, Cheng: 76.4 +/- 2.8 mm male)"]
  tibial_plateau_ap: [51, mm, leg_breadth, "PMC9703208 Table 5 (48-54 mm male, mid value)"]
  tibia_midshaft_ap: [30, mm, leg_breadth, "placeholder (display mesh, reference/anatomy.md)"]
  tibia_midshaft_ml: [24, mm, leg_breadth, "placeholder (display mesh, reference/anatomy.md)"]
  tibia_distal_ap: [40, mm, leg_breadth, "placeholder"]
  tibia_crest: [0.12, "-", none, "placeholder (triangular section amplitude)"]
  # --- fibula ---
  fibula_midshaft_ap: [12, mm, leg_breadth, "placeholder (display mesh, reference/anatomy.md)"]
  fibula_midshaft_ml: [15, mm, leg_breadth, "placeholder (display mesh, reference/anatomy.md)"]
  fibula_head_diameter: [24, mm, leg_breadth, "placeholder"]
  lateral_malleolus_ap: [22, mm, leg_breadth, "placeholder"]
  lateral_malleolus_ml: [14, mm, leg_breadth, "placeholder"]
  fibula_head_below_plateau: [14, mm, leg_length, "placeholder"]
  # --- distal femur ---
  femur_modelled_length: [120, mm, leg_length, "placeholder (distal femur stump length)"]
  femur_condyle_width: [80, mm, leg_breadth, "placeholder (about the plateau width; OpenSim femur_r.vtp: 75 mm)"]
  femur_condyle_height: [56, mm, leg_breadth, "placeholder (OpenSim femur_r.vtp: 58 mm antero-posterior)"]
  femur_shaft_diameter: [28, mm, leg_breadth, "placeholder"]
  femur_condyle_radius: [26, mm, leg_length, "placeholder (posterior condyle, contact region)"]
  femur_notch_depth: [8, mm, leg_breadth, "OpenSim gait2392 femur_r.vtp: the notch roof 9-14 mm above the lowest condyle points (distal to posterior); 8 mm is the deepest the O-grid takes within the VIVA+ skew and Jacobian limits at levels 0-2 (10 mm: skew 61 deg at level 2)"]
  femur_notch_width: [26, mm, leg_breadth, "OpenSim gait2392 femur_r.vtp: about 20 mm between the condyles (their lowest points 45 mm apart); here the full width of the eased notch, kept narrow enough that the level-0 condyle nodes lie on the contact cylinder (femur-tibia gap)"]
  femur_groove_depth: [5, mm, leg_breadth, "placeholder (patellar groove; the OpenSim surface is too coarse to read it)"]
  femur_groove_width: [30, mm, leg_breadth, "placeholder (patellar groove, between the two anterior ridges)"]
  femur_core_follow: [0.6, "-", none, "placeholder (mesher): fraction of the notch and groove depths the O-grid core follows"]
  # --- cartilage gaps: model-spec section 8 (thesis) ---
  gap_femur_tibia: [2.0, mm, none, "thesis, model-spec section 8"]
  gap_tibia_fibula: [3.3, mm, none, "thesis, model-spec section 8"]
  gap_talus_tibia: [1.0, mm, none, "thesis, model-spec section 8"]
  gap_talus_fibula: [1.0, mm, none, "thesis, model-spec section 8"]
  gap_calcaneus_talus: [1.0, mm, none, "thesis, model-spec section 8"]
  gap_talus_forefoot: [0.5, mm, none, "thesis, model-spec section 8"]
  gap_calcaneus_forefoot: [0.5, mm, none, "thesis, model-spec section 8"]
  gap_tarsal_metatarsal: [1.0, mm, none, "placeholder (rigid bodies joined by a revolute joint)"]
  attachment_radius: [4, mm, none, "placeholder (spread of a ligament or muscle attachment over the surface nodes around its point; the weighted mean of those nodes is the point at any mesh level)"]

# Part properties: thesis Table C.4 (model-spec section 3). Thickness mm, density kg/m3,
# target mass g (thesis Table C.4 masses).
parts:
  femur_cortical: {thickness: 1.5, density: 2000, target_mass: 619.0, source: "thesis Table C.4"}
  femur_trabecular: {density: 1100, target_mass: 193.8, source: "thesis Table C.4"}
  tibia_proximal_cortical: {thickness: 2.5, density: 20000, target_mass: 708.1, source: "thesis Table C.4"}
  tibia_proximal_trabecular: {density: 11000, target_mass: 1078.8, source: "thesis Table C.4"}
  tibia_diaphysis_cortical: {thickness: 2.5, density: 18000, target_mass: 771.2, source: "thesis Table C.4"}
  tibia_distal_cortical: {thickness: 2.5, density: 12000, target_mass: 242.6, source: "thesis Table C.4"}
  tibia_distal_trabecular: {density: 6600, target_mass: 206.5, source: "thesis Table C.4"}
  fibula_proximal_cortical: {thickness: 2.0, density: 6000, target_mass: 33.5, source: "thesis Table C.4"}
  fibula_diaphysis_cortical: {thickness: 2.0, density: 1500, target_mass: 37.8, source: "thesis Table C.4"}
  fibula_distal_cortical: {thickness: 2.0, density: 1500, target_mass: 9.1, source: "thesis Table C.4"}
  # The thesis's talus and calcaneus were shells alone, 3 mm thick (Table C.4): the shell stood
  # for the whole bone. Here a crushable trabecular core fills them (data/legmodel/leg-model.yaml,
  # bones.trabecular), and the shell is the cortex over it: the thin tarsal cortex, its thickness
  # calibrated on the calibration test UVa 5d. On the talus's edge corners with the crushable
  # bone fully integrated (CFC 600, against 4800 N): 0.10 mm, 4947 N at level 0 and 4938 N at
  # level 1. On uniform angles and one-point bone: 0.15 mm, 4582 N; 0.25 mm, 5224 N. On the flat
  # facet of earlier stops: 0.5 mm, 5029 N; 1 mm, 6776 N; 3 mm, the foot never collapsed and the
  # force reached 10.9 kN.
  talus_cortical: {thickness: 0.10, density: 2000, target_mass: 68.4, source: "thickness: calibrated on UVa 5d at level 0 and checked at level 1 on the talus's edge corners with the crushable bone fully integrated (0.15 on uniform angles, 0.5 on the flat facet), an effective value under the anatomical few tenths of a millimetre (thesis Table C.4: 3.0 for shell-only bones; docs/validation.md); density, mass: thesis Table C.4"}
  talus_trabecular: {density: 1100, source: "placeholder (thesis had no trabecular talus; femur value)"}
  calcaneus_cortical: {thickness: 0.10, density: 4000, target_mass: 128.3, source: "thickness: calibrated on UVa 5d (as the talus); density, mass: thesis Table C.4"}
  calcaneus_trabecular: {density: 1100, source: "placeholder (thesis had no trabecular calcaneus; femur value)"}
  plantar_tissue: {density: 1630, source: "thesis, model-spec section 7"}
  tarsals_rigid: {thickness: 1.0, density: 0, source: "rigid body: mass from thesis Table C.2; thickness placeholder"}
  metatarsals_rigid: {thickness: 1.0, density: 0, source: "rigid body: mass from thesis Table C.2; thickness placeholder"}
  phalanges_rigid: {thickness: 1.0, density: 0, source: "rigid body: mass from thesis Table C.2; thickness placeholder"}

# Forefoot rigid bodies, thesis Table C.2 (model-spec section 4), male50. CG in mm from the heel
# origin; the thesis z is read as height above the sole (SAE z = -value), an interpretation.
# Masses scale with the cube of the length factor, CGs with the foot length/breadth/height factors.
rigid_bodies:
  tarsals: {mass: 64.7, cg: [108, 12, 55], inertia: [24.2, 20.6, 28.5], source: "thesis Table C.2"}
  metatarsals: {mass: 125.5, cg: [149, -10, 33], inertia: [74.9, 85.9, 124.4], source: "thesis Table C.2"}
  phalanges: {mass: 46.2, cg: [201, 23, 27], inertia: [26.9, 9.8, 32.7], source: "thesis Table C.2"}

# Ligament attachments, muscle ends and sensor sites as points on a bone's outer surface in its
# own sweep coordinates: tau in [0,1] along the bone (tibia/fibula: proximal to distal, theta in deg
# from anterior, 90 lateral; femur (horizontal, knee at 90 deg) and foot bones: posterior to anterior,
# theta 0 lateral, 90 inferior). All positions: placeholder (anatomical descriptions). A fourth
# value is the attachment's own patch radius in mm (otherwise attachment_radius).
attachments:
  lig_ATiT_tibia: [tibia, 0.985, -60]
  lig_ATiT_talus: [talus, 0.72, -60]
  lig_PTiT_tibia: [tibia, 0.99, -120]
  lig_PTiT_talus: [talus, 0.15, 150]
  lig_TiC_tibia: [tibia, 0.995, -90]
  lig_TiC_calcaneus: [calcaneus, 0.55, 165]
  lig_ATaF_fibula: [fibula, 0.96, -40]
  lig_ATaF_talus: [talus, 0.62, -30]
  lig_PTaF_fibula: [fibula, 0.97, -140]
  lig_PTaF_talus: [talus, 0.08, -40]
  lig_CaF_fibula: [fibula, 0.995, 180]
  lig_CaF_calcaneus: [calcaneus, 0.45, -40]
  lig_ATiF_tibia: [tibia, 0.95, 40]
  lig_ATiF_fibula: [fibula, 0.93, -45]
  lig_PTiF_tibia: [tibia, 0.95, 140]
  lig_PTiF_fibula: [fibula, 0.93, -135]
  lig_TaN_talus: [talus, 0.9, -90]
  lig_TaN_tarsals: [tarsals, 0.05, -90]
  lig_CaN_calcaneus: [calcaneus, 0.8, 150]
  lig_CaN_tarsals: [tarsals, 0.1, 135]
  lig_CaCu_calcaneus: [calcaneus, 0.9, 60]
  lig_CaCu_tarsals: [tarsals, 0.1, 45]
  lig_LP_calcaneus: [calcaneus, 0.3, 90]
  lig_LP_metatarsals: [metatarsals, 0.1, 80]
  # Plantar aponeurosis: medial process of the calcaneal tuberosity to the plantar bases of the
  # proximal phalanges (it wraps under the metatarsal heads).
  lig_PF_calcaneus: [calcaneus, 0.12, 95]
  lig_PF_phalanges: [phalanges, 0.05, 90]
  iom_fibula_proximal: [fibula, 0.1, -90]
  iom_tibia_proximal: [tibia, 0.14, 60]
  iom_fibula_distal: [fibula, 0.8, -90]
  iom_tibia_distal: [tibia, 0.8, 80]
  muscle_soleus_origin: [fibula, 0.15, 180]
  muscle_gastrocnemius_lateral_origin: [femur, 0.8, 70]
  muscle_gastrocnemius_medial_origin: [femur, 0.8, 110]
  # The Achilles tendon inserts across the posterior face of the calcaneal tuberosity, from its
  # medial to its lateral border (Chao et al. 1997, Foot Ankle Int 18:81), as a crescent of mean
  # radius of curvature 20.4 mm in transverse section (Lohrer et al. 2008, Clin Orthop 466:2230):
  # a footprint about 20 mm across, radius 10 mm. On the 4 mm patch of the other attachments the
  # tendon's 1-2 kN went into three shell nodes; at level 1 uva-7d's clamping tore the 0.1 mm
  # cortex under them (plastic strain 0.8 at 6.5 ms) and the run failed at 8.7 ms.
  muscle_achilles_insertion: [calcaneus, 0.02, -90, 10]
  sensor_tibia_cube: [tibia, 0.35, 0]
  sensor_foot_cube: [tarsals, 0.6, -150]
