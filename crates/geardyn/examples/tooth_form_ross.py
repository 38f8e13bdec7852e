# The ROSS reference of tests/tooth_form_reference.rs (issue 17), run as a user would:
#   python3 -m venv /tmp/rossvenv && /tmp/rossvenv/bin/pip install ross-rotordynamics "plotly<6"
#   /tmp/rossvenv/bin/python tooth_form_ross.py
# (ross-rotordynamics 2.3.0 fails to import with plotly 7: 'scattermapbox'; plotly<6 works.)
import json
import warnings

import numpy as np
import ross
from ross.gear_element import GearElementTVMS, Mesh
from ross.materials import Material

mat = Material("Gear_steel", rho=7810, E=206e9, Poisson=0.3)
pairs = [(19, 34, 4, 30, 50), (25, 25, 3, 30, 30), (40, 60, 2, 30, 50), (62, 62, 2, 35, 35)]
print("ross", ross.__version__)
for z1, z2, m, b1, b2 in pairs:  # teeth, module mm, bores mm
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        gear = lambda n, z, b: GearElementTVMS(n=n, material=mat, width=0.02, bore_diameter=b * 1e-3,
                                               module=m * 1e-3, n_teeth=z, pr_angle=np.deg2rad(20))
        g1, g2 = gear(0, z1, b1), gear(1, z2, b2)
        k = np.array(Mesh(g1, g2).stiffness_range)  # 1000 points over one mesh period
    print(json.dumps(dict(pair=f"{z1}/{z2} m{m}", mean=k[:-1].mean(), max=k.max(), min=k.min())))
    if (z1, z2) in [(19, 34), (62, 62)]:
        for pa in (0.35, 0.40):  # one tooth, contact at pressure angle pa
            beta = g1._to_tau(pa)
            print(f"  z={z1} pa={pa}: 1/kb={g1._inv_kb(beta)!r} 1/ks={g1._inv_ks(beta)!r} 1/ka={g1._inv_ka(beta)!r}")
