#!/usr/bin/env python3
# Writes models/urdf/<id>.urdf from the hand-written MJCF models/robots/<id>.xml (the reference):
# python3 models/urdf/from_mjcf.py rv2a|ur5|kr6, run from the source root. Standard library only.
# tests/importer/arm_vs_mjcf_test.cpp checks that the two agree.
import types, sys
np = types.SimpleNamespace()
import math
class V(list):
    def __add__(a, b): return V(x + y for x, y in zip(a, b))
    def __sub__(a, b): return V(x - y for x, y in zip(a, b))
    def __mul__(a, k): return V(x * k for x in a)
    __rmul__ = __mul__
    def __truediv__(a, k): return V(x / k for x in a)
    def __neg__(a): return V(-x for x in a)
    def __getitem__(a, i):
        r = list.__getitem__(a, i)
        return V(r) if isinstance(i, slice) else r
class M:
    def __init__(self, rows): self.r = [list(map(float, row)) for row in rows]
    def __getitem__(self, ij):
        i, j = ij
        if isinstance(i, slice): return V(self.r[k][j] for k in range(3))
        return self.r[i][j]
    def __matmul__(a, b):
        if isinstance(b, M): return M([[sum(a.r[i][k] * b.r[k][j] for k in range(3)) for j in range(3)] for i in range(3)])
        return V(sum(a.r[i][k] * b[k] for k in range(3)) for i in range(3))
    def __add__(a, b): return M([[a.r[i][j] + b.r[i][j] for j in range(3)] for i in range(3)])
    def __mul__(a, k): return M([[a.r[i][j] * k for j in range(3)] for i in range(3)])
    __rmul__ = __mul__
def array(x):
    x = list(x)
    if x and isinstance(x[0], (list, tuple, V)): return M(x)
    return V(float(v) for v in x)
asarray = lambda x, dtype=None: V(float(v) for v in x)
def eye(n): return M([[1.0 if i == j else 0.0 for j in range(3)] for i in range(3)])
class linalg:
    @staticmethod
    def norm(v): return math.sqrt(sum(x * x for x in v))
def cross(a, b): return V([a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0]])
np.V, np.M, np.array, np.asarray, np.eye, np.linalg, np.cross = V, M, array, asarray, eye, linalg, cross
import sys, math, xml.etree.ElementTree as ET

def quat_to_R(q):
    n_=np.linalg.norm(q); w,x,y,z = [v/n_ for v in q]
    return np.M([[1-2*(y*y+z*z),2*(x*y-w*z),2*(x*z+w*y)],[2*(x*y+w*z),1-2*(x*x+z*z),2*(y*z-w*x)],[2*(x*z-w*y),2*(y*z+w*x),1-2*(x*x+y*y)]])
def axis_angle(a, t):
    a = np.asarray(a,float); a = a/np.linalg.norm(a)
    K = np.array([[0,-a[2],a[1]],[a[2],0,-a[0]],[-a[1],a[0],0]])
    return np.eye(3)+K*math.sin(t)+(K@K)*(1-math.cos(t))
def rpy(R):
    # R = Rz(y) Ry(p) Rx(r)
    p = math.asin(max(-1,min(1,-R[2,0])))
    if abs(math.cos(p)) > 1e-9:
        r = math.atan2(R[2,1],R[2,2]); y = math.atan2(R[1,0],R[0,0])
    else:
        r = 0; y = math.atan2(-R[0,1],R[1,1])
    return r,p,y
def f(v):
    if abs(v) < 1e-15: v = 0.0
    return ('%.12g' % v)
def fv(v): return ' '.join(f(x) for x in v)
def nums(s): return np.V(float(x) for x in s.split())

rid = sys.argv[1]
root = ET.parse(f'models/robots/{rid}.xml').getroot()
header = {
 'rv2a': 'Mitsubishi RV-2A',
 'ur5': 'Universal Robots UR5 (CB series)',
 'kr6': 'KUKA KR 6 R900 sixx',
}[rid]
# defaults
classes = {}
def read_defaults(el, parent):
    for d in el.findall('default'):
        name = d.get('class', 'main')
        c = {'geom': dict(parent['geom']), 'joint': dict(parent['joint'])}
        for t in ('geom','joint'):
            e = d.find(t)
            if e is not None: c[t].update(e.attrib)
        classes[name] = c
        read_defaults(d, c)
read_defaults(root.find('default'), {'geom': {}, 'joint': {}})
deg = math.pi/180
custom = root.find('custom')
meta = {e.get('name'): e.get('data') for e in custom}
arm_joints = meta['teletwin_arm_joints'].split()
speeds = nums(meta['teletwin_max_speed_deg_s']); accels = nums(meta['teletwin_max_accel_deg_s2'])
acts = {}
for a in root.find('actuator'):
    acts[a.get('joint') or a.get('tendon')] = a.attrib
equal = root.find('equality').find('joint')

links, joints, ext_j, ext_c = [], [], [], []
tool_name = 'tool0' if rid == 'ur5' else 'flange'
def geom_elems(g, cls):
    a = dict(classes[cls]['geom']); a.update(g.attrib)
    name = a['name']; t = a.get('type','sphere'); size = nums(a['size'])
    out = []  # (name, origin xyz, rpy, geometry xml)
    R = np.eye(3)
    if 'quat' in a: R = quat_to_R(nums(a['quat']))
    if 'euler' in a: e = nums(a['euler'])*deg; R = axis_angle([1,0,0],e[0]) if e[0] else (axis_angle([0,1,0],e[1]) if e[1] else axis_angle([0,0,1],e[2]))
    if 'fromto' in a:
        ft = nums(a['fromto']); p0, p1 = np.V(ft[:3]), np.V(ft[3:])
        c = (p0+p1)/2; d = p1-p0; L = np.linalg.norm(d); z = d/L
        # rotation taking z to d
        v = np.cross([0,0,1], z); s_ = np.linalg.norm(v); cth = z[2]
        if s_ < 1e-12: R = np.eye(3) if cth > 0 else axis_angle([1,0,0], math.pi)
        else: R = axis_angle(v/s_, math.atan2(s_, cth))
        r = size[0]
        out.append((name, c, R, f'<cylinder radius="{f(r)}" length="{f(L)}"/>'))
        if t == 'capsule':
            out.append((name+'_cap0', p0, np.eye(3), f'<sphere radius="{f(r)}"/>'))
            out.append((name+'_cap1', p1, np.eye(3), f'<sphere radius="{f(r)}"/>'))
    else:
        p = nums(a.get('pos','0 0 0'))
        if t == 'box': out.append((name, p, R, f'<box size="{fv(size*2)}"/>'))
        elif t == 'cylinder': out.append((name, p, R, f'<cylinder radius="{f(size[0])}" length="{f(2*size[1])}"/>'))
        elif t == 'sphere': out.append((name, p, R, f'<sphere radius="{f(size[0])}"/>'))
        elif t == 'capsule':
            out.append((name, p, R, f'<cylinder radius="{f(size[0])}" length="{f(2*size[1])}"/>'))
            for k, sgn in ((0,-1),(1,1)):
                out.append((name+f'_cap{k}', p+R[:,2]*(sgn*size[1]), np.eye(3), f'<sphere radius="{f(size[0])}"/>'))
        else: raise SystemExit('geom type '+t)
    contact = {k: a[k] for k in ('condim','friction','solref','solimp') if k in a}
    return out, contact, ('dark' if 'pad' in cls else 'grey')

def body(b, parent_link, cls, R_parent_unused=None):
    cls = b.get('childclass', cls)
    name = b.get('name')
    lname = 'base_link' if name == 'base' else name
    L = [f'  <link name="{lname}">']
    inert = b.find('inertial')
    if inert is not None:
        L.append('    <inertial>')
        L.append(f'      <origin xyz="{fv(nums(inert.get("pos")))}" rpy="0 0 0"/>')
        L.append(f'      <mass value="{f(float(inert.get("mass")))}"/>')
        d = nums(inert.get('diaginertia'))
        L.append(f'      <inertia ixx="{f(d[0])}" ixy="0" ixz="0" iyy="{f(d[1])}" iyz="0" izz="{f(d[2])}"/>')
        L.append('    </inertial>')
    for g in b.findall('geom'):
        gcls = g.get('class', cls)
        parts, contact, mat = geom_elems(g, gcls)
        for (gname, p, R, geo) in parts:
            org = f'<origin xyz="{fv(p)}" rpy="{fv(rpy(R))}"/>'
            L.append(f'    <visual>\n      {org}\n      <geometry>{geo}</geometry>\n      <material name="{mat}"/>\n    </visual>')
            L.append(f'    <collision name="{gname}">\n      {org}\n      <geometry>{geo}</geometry>\n    </collision>')
            if contact:
                ext_c.append(f'    <collision name="{gname}" ' + ' '.join(f'{k}="{v}"' for k, v in sorted(contact.items())) + '/>')
    L.append('  </link>')
    links.append('\n'.join(L))
    for s in b.findall('site'):
        sname = s.get('name'); link = tool_name if sname == 'flange' else sname
        links.append(f'  <link name="{link}"/>')
        joints.append(f'  <joint name="{link}_fixed" type="fixed">\n    <parent link="{lname}"/>\n    <child link="{link}"/>\n'
                      f'    <origin xyz="{fv(nums(s.get("pos","0 0 0")))}" rpy="0 0 0"/>\n  </joint>')
    for c in b.findall('body'):
        ccls = c.get('childclass', cls)
        j = c.find('joint')
        ja = dict(classes[j.get('class', ccls)]['joint']); ja.update(j.attrib)
        jname = ja['name']; axis = nums(ja.get('axis','0 0 1')); jt = ja.get('type','hinge')
        ref = float(ja.get('ref','0')) * (deg if jt == 'hinge' else 1)
        rng = nums(ja['range']) * (deg if jt == 'hinge' else 1.0)
        R = np.eye(3)
        if 'quat' in c.attrib: R = quat_to_R(nums(c.get('quat')))
        if 'euler' in c.attrib:
            e = nums(c.get('euler'))*deg
            R = axis_angle([1,0,0],e[0]) @ axis_angle([0,1,0],e[1]) @ axis_angle([0,0,1],e[2])
        pos = nums(c.get('pos','0 0 0'))
        if jt == 'hinge': R = R @ axis_angle(axis, -ref)
        else: pos = pos - R @ (axis*(ref/np.linalg.norm(axis)))
        if jname in arm_joints:
            i = arm_joints.index(jname); act = acts[jname]
            effort = nums(act['forcerange'])[1]; vel = speeds[i]*deg
            ext_j.append(f'    <joint name="{jname}"' + (f' home="{f(ref)}"' if ref else '') +
                         (f' armature="{ja["armature"]}"' if 'armature' in ja else '') +
                         f' kp="{act["kp"]}" max_accel="{f(accels[i]*deg)}"/>')
        else:
            act = acts['gripper']; effort = nums(act['forcerange'])[1]; vel = 0.1
            ext_j.append(f'    <joint name="{jname}"' + (f' armature="{ja["armature"]}"' if 'armature' in ja else '') + '/>')
        jt_u = 'revolute' if jt == 'hinge' else 'prismatic'
        J = [f'  <joint name="{jname}" type="{jt_u}">', f'    <parent link="{lname}"/>', f'    <child link="{c.get("name")}"/>',
             f'    <origin xyz="{fv(pos)}" rpy="{fv(rpy(R))}"/>', f'    <axis xyz="{fv(axis)}"/>',
             f'    <limit lower="{f(rng[0])}" upper="{f(rng[1])}" effort="{f(effort)}" velocity="{f(vel)}"/>',
             f'    <dynamics damping="{ja.get("damping","0")}" friction="0"/>']
        if jname == equal.get('joint1'):
            pc = nums(equal.get('polycoef'))
            J.append(f'    <mimic joint="{equal.get("joint2")}" multiplier="{f(pc[1])}" offset="{f(pc[0])}"/>')
        J.append('  </joint>')
        joints.append('\n'.join(J))
        body(c, lname, ccls)

wb = root.find('worldbody')
body(wb.find('body'), None, 'main')
# MJCF comment header
comment = root.find('.')  # not available via ET; reuse the doc text
src = open(f'models/robots/{rid}.xml').read()
mj_comment = src[src.index('<!--')+4: src.index('-->')].strip('\n')
out = ['<?xml version="1.0"?>',
       f'<!-- {header}: teletwin\'s URDF of the arm, the same figures as the hand-written MJCF',
       f'     models/robots/{rid}.xml (the reference; docs/MODELS.md states their sources). Link frames are',
       f'     the MJCF body frames at the same joint angles (link i moved by joint i, names as there),',
       f'     so per-link masses and inertias are the MJCF\'s, geoms are the MJCF primitives (a capsule is',
       f'     a cylinder and two spheres), and the <teletwin> block carries what URDF cannot state: home',
       f'     (the MJCF joint refs), armature, servo kp, acceleration limits, the gripper, pad contacts.',
       f'     Joint velocity limits are the maker\'s rated speeds (the fingers\' 0.1 m/s is a placeholder',
       f'     teletwin does not read); efforts are the MJCF torque limits. Written by from_mjcf.py.',
       f'     Import: teletwin import models/urdf/{rid}.urdf --out models/robots/NAME.xml',
       f'     The MJCF\'s own notes follow.',
       '',
       mj_comment.replace('--', '-'),
       '-->',
       f'<robot name="{rid}">',
       '  <material name="grey"><color rgba="0.7 0.7 0.72 1"/></material>',
       '  <material name="dark"><color rgba="0.15 0.15 0.15 1"/></material>']
out += links + joints
out.append('  <teletwin>')
out += ext_j
out.append('    <gripper joint="finger_left" kp="' + acts['gripper']['kp'] + '"/>')
out.append('    <tcp link="tcp"/>')
out += ext_c
out.append('  </teletwin>')
out.append('</robot>')
open(f'models/urdf/{rid}.urdf','w').write('\n'.join(out)+'\n')
