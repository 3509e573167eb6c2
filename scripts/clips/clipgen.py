"""Writes a sinew clip from a compact spec: header comment, name, duration, loop, tracks."""
def write(path, name, duration, loop, comment, tracks):
    out = ['<?xml version="1.0" encoding="UTF-8"?>', '<!--']
    out += ['  ' + l if l else '' for l in comment.strip('\n').split('\n')]
    out.append('-->')
    out.append(f'<animation name="{name}" duration="{duration:g}"' + (' loop="true"' if loop else '') + '>')
    for item in tracks:
        if isinstance(item, str):
            out.append(f'  <!-- {item} -->')
            continue
        muscle, keys = item
        out.append(f'  <track muscle="{muscle}" interpolation="smooth">')
        for t, v in keys:
            out.append(f'    <key time="{t:g}" value="{round(v, 3):g}"/>')
        out.append('  </track>')
    out.append('</animation>')
    open(path, 'w').write('\n'.join(out) + '\n')

def hold(t0, t1, t2, t3, v, end=None):
    """0 at t0, up to v by t1, held to t2, back to 0 by t3 (and at end, when given)."""
    k = [(0, 0)] if t0 > 0 else []
    k += [(t0, 0), (t1, v), (t2, v), (t3, 0)]
    if end is not None and end > t3: k.append((end, 0))
    return k
