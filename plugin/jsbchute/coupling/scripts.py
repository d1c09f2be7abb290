"""The JSBSim root, and the initialization and run-script files jsbchute writes.

Every name and path written into them is escaped as XML (:func:`xml.sax.saxutils.quoteattr`,
:func:`xml.sax.saxutils.escape`): a folder whose name holds ``&``, ``<`` or ``"`` is a folder like any other.
A drop's property values are not written into scripts: :class:`~jsbchute.coupling.drop.Drop` sets them in
JSBSim's property tree before the initial conditions. A script jsbchute writes declares only its own: the
deployment's delay and time (:data:`DEPLOY_DELAY`), so that two drops of a mission differ in their values only.
"""

import math
import re
from pathlib import Path
from xml.etree import ElementTree
from xml.sax.saxutils import escape, quoteattr

from ..errors import InputError
from .contract import DEPLOY, LEGACY, LEGACY_AIRCRAFT_DISTANCE, RELEASE, SYSTEMS
from .reactions import AIRCRAFT_DISTANCE


def jsbsim_root():
    """The JSBSim root directory holding ``aircraft/``, ``systems/`` and ``scripts/``.

    In a source checkout it is the repository root; an installed package
    carries a copy in ``jsbchute/jsbsim_root``.

    Returns
    -------
    Path
    """
    package = Path(__file__).resolve().parents[1]
    source = package.parents[1]
    if (source / "aircraft").is_dir() and (source / "scripts").is_dir():
        return source
    return package / "jsbsim_root"


def script_root(script):
    """The JSBSim root a run script flies in, when none is given: the script's folder's parent.

    As JSBSim's own layout has it (ROOT/scripts/NAME.xml beside ROOT/aircraft/),
    a script in another root resolves its aircraft there; a script with no
    aircraft/ beside its folder (one jsbchute wrote in a temporary folder, say)
    flies in :func:`jsbsim_root`.

    Parameters
    ----------
    script : Path
        The run script.

    Returns
    -------
    Path
    """
    candidate = Path(script).resolve().parent.parent
    return candidate if (candidate / "aircraft").is_dir() else jsbsim_root()


def list_models(root=None):
    """Names of the models under ``root``/aircraft: the folders NAME that hold NAME.xml.

    Parameters
    ----------
    root : Path, optional
        A JSBSim root; defaults to :func:`jsbsim_root`.

    Returns
    -------
    list of str
        Sorted model names.
    """
    aircraft = Path(root or jsbsim_root()) / "aircraft"
    if not aircraft.is_dir():
        return []
    return sorted(p.name for p in aircraft.iterdir() if (p / f"{p.name}.xml").is_file())


#: A latitude's geocentric and geodetic values closer than this are one point (the equator, the poles) [deg].
SAME_LATITUDE_DEG = 1e-9
#: Nautical miles in a degree of latitude (one minute of arc each) [nm/deg].
NM_PER_DEG = 60.0


def outputs_aside(fdm, folder):
    """Keep a model's and its script's own ``<output>`` files out of the user's folders: none written.

    JSBSim writes each ``<output>`` file (``aircraft/ball``'s ``BallOut.csv``) under its output path, the
    root by default, at every run; jsbchute writes its own history. Called before the script is loaded
    (JSBSim names the files as it reads them): the files go to ``folder``, and the outputs are disabled
    (JSBSim still opens them, empty, at its initial conditions).

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A JSBSim before its run script is loaded.
    folder : str or Path
        A folder of the drop's own, removed after it.
    """
    fdm.set_output_path(str(folder))
    fdm.disable_output()


def check_release_latitude(fdm, script, source=None):
    """Refuse a release latitude JSBSim takes as geocentric because its ``type`` was left out.

    JSBSim reads ``<latitude>`` as geocentric unless ``type="geod"``: 35.17 deg without it starts at
    35.35 deg geodetic, a map's latitude, 11 nm north. At the equator (and the poles) the two agree.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A JSBSim with the run script loaded and its initial conditions run.
    script : Path
        The run script: its ``<use initialize=...>`` names the file, relative to the model's folder.
    source : str or Path, optional
        Named in the message; default the script.

    Raises
    ------
    InputError
        Naming the file, the latitude JSBSim starts at and what to write.
    """
    try:
        use = ElementTree.parse(script).getroot().find("use")
        name = Path(use.get("initialize", ""))
        path = name if name.is_absolute() else Path(fdm.get_full_aircraft_path()) / name
        path = path if path.suffix else path.with_suffix(".xml")
        latitudes = list(ElementTree.parse(path).getroot().iter("latitude"))
    except (OSError, ElementTree.ParseError, AttributeError):
        return  # JSBSim loaded it; what it could not be read here for is JSBSim's to say
    # JSBSim takes type="geod" (or "geodetic") as geodetic, any other type or none as geocentric.
    untyped = [element for element in latitudes if not element.get("type", "").strip()]
    geocentric, geodetic = fdm["ic/lat-gc-deg"], fdm["ic/lat-geod-deg"]
    if untyped and abs(geodetic - geocentric) > SAME_LATITUDE_DEG:
        raise InputError(
            f"{source or script}: {path.name}'s <latitude> has no type, so JSBSim takes it as geocentric: the load "
            f"would start at {geodetic:.4f} deg geodetic (a map's latitude), {abs(geodetic - geocentric) * NM_PER_DEG:.1f}"
            f" nm from {geocentric:.4f} deg; write <latitude unit=\"DEG\" type=\"geod\"> for a map's latitude "
            "(or type=\"geoc\" for a geocentric one)")


def release_initialization(altitude_ft, velocity_fps, heading_deg=0.0, latitude_deg=0.0, longitude_deg=0.0,
                           ground_elevation_ft=0.0, wind_north_fps=0.0, wind_east_fps=0.0):
    """A JSBSim initialization file: a level release.

    Parameters
    ----------
    altitude_ft : float
        Altitude above sea level [ft].
    velocity_fps : float
        Speed along the heading through the air, level [ft/s].
    heading_deg : float
        Heading [deg], 0 north, 90 east.
    latitude_deg, longitude_deg : float
        Geodetic latitude and longitude [deg].
    ground_elevation_ft : float
        Ground elevation above sea level [ft].
    wind_north_fps, wind_east_fps : float
        The wind at the release [ft/s], which jsbchute writes to JSBSim's
        atmosphere from the first step: the load leaves with the releasing
        aircraft's velocity over the ground, ``velocity_fps`` along the heading
        plus the wind.

    Returns
    -------
    str
        The ``<initialize>`` document.
    """
    heading = math.radians(heading_deg)
    # Body axes of a level load on the heading: u along it, v to its right.
    along = velocity_fps + wind_north_fps * math.cos(heading) + wind_east_fps * math.sin(heading)
    across = -wind_north_fps * math.sin(heading) + wind_east_fps * math.cos(heading)
    return f"""<?xml version="1.0"?>
<initialize name="release">
  <ubody unit="FT/SEC">{along:.10g}</ubody>
  <vbody unit="FT/SEC">{across:.10g}</vbody>
  <latitude unit="DEG" type="geod">{latitude_deg:.12g}</latitude>
  <longitude unit="DEG">{longitude_deg:.12g}</longitude>
  <psi unit="DEG">{heading_deg:.10g}</psi>
  <elevation unit="FT">{ground_elevation_ft:.10g}</elevation>
  <altitudeMSL unit="FT">{altitude_ft:.10g}</altitudeMSL>
</initialize>
"""


def canopy_prefix(name):
    """The property namespace of the canopy ``name``: ``parachute`` (the single canopy), else ``parachutes/NAME``."""
    return LEGACY if name == LEGACY else f"{SYSTEMS}/{name}"


#: The run script's own properties of a drop jsbchute writes: the deployment's delay [s] (after release, or after
#: the static line is stretched), the time it is due [s] (:data:`NEVER_S` until the static line is stretched) and
#: whether the static line is stretched (a command, 1 once given). A script's values are declared in its
#: ``<run>``: two drops that differ only in them and in their release share one loaded model (coupling/pool.py).
DEPLOY_DELAY = "jsbchute/deploy-delay-sec"
DEPLOY_TIME = "jsbchute/deploy-time-sec"
STATIC_LINE_STRETCHED = "jsbchute/static-line-stretched"
#: A deployment time no drop reaches [s].
NEVER_S = 1e9


def drop_script(model, initialization, deploy_delay_s, static_line_ft=None, canopy=LEGACY, main=None,
                main_height_agl_ft=None, release_first=True):
    """A JSBSim run script: release at t = 0, then deployment.

    The deployment's delay is the script's property :data:`DEPLOY_DELAY`. A static line stretched sets
    :data:`DEPLOY_TIME` to the time plus the delay (JSBSim's event ``<delay>`` takes only a number), and the
    deployment comes at the start of the first step from then, as such a delay would bring it.

    Parameters
    ----------
    model : str
        The model under the JSBSim root's ``aircraft/``.
    initialization : str or Path
        The initialization file (see :func:`release_initialization`).
    deploy_delay_s : float
        Deployment after release, or after the static line is stretched [s].
    static_line_ft : float, optional
        Static-line length [ft]: deployment comes ``deploy_delay_s`` after the
        load is this far from the aircraft.
    canopy : str
        The canopy deployed first: ``parachute`` (the single canopy of
        ``systems/parachute-flat28.xml``) or NAME of ``parachutes/NAME/``.
    main, main_height_agl_ft : str and float, optional
        A second canopy deployed as the load passes this height above the
        ground [ft], as an automatic activation device does.
    release_first : bool
        Whether the first canopy is released when the second deploys (a drogue
        cut away), or stays on.

    Returns
    -------
    str
        The ``<runscript>`` document (run to 3600 s at dt = 1/120 s).
    """
    first = canopy_prefix(canopy)
    # The single canopy's own system declares its static-line distance; the reactions file, everyone's.
    properties, deploy = _deploy_events(f"{first}/{DEPLOY}", deploy_delay_s, static_line_ft,
                                        LEGACY_AIRCRAFT_DISTANCE if canopy == LEGACY else AIRCRAFT_DISTANCE)
    if main is not None:
        deploy += _main_events(first, canopy_prefix(main), main_height_agl_ft, release_first)
    return f"""<?xml version="1.0"?>
<runscript name={quoteattr(f"jsbchute drop of {model}")}>
  <use aircraft={quoteattr(str(model))} initialize={quoteattr(str(Path(initialization).resolve()))}/>
  <run start="0.0" end="3600" dt="0.00833333">{properties}{deploy}
  </run>
</runscript>
"""


def _deploy_events(command, deploy_delay_s, static_line_ft, distance):
    """The script's own properties and the events that give the first canopy's deploy ``command``: on time, or
    (with a static line) once the aircraft's ``distance`` reaches its length, plus the delay."""
    properties = f"""
    <property value="{deploy_delay_s:.6g}">{DEPLOY_DELAY}</property>"""
    if static_line_ft is None:
        return properties, f"""
    <event name="deploy">
      <condition>simulation/sim-time-sec ge {DEPLOY_DELAY}</condition>
      <set name={quoteattr(command)} value="1"/>
    </event>"""
    properties += f"""
    <property value="{NEVER_S:g}">{DEPLOY_TIME}</property>
    <property value="0">{STATIC_LINE_STRETCHED}</property>"""
    return properties, f"""
    <event name="static line stretched">
      <condition>{distance} ge {static_line_ft:.6g}</condition>
      <set name="{STATIC_LINE_STRETCHED}" value="1"/>
      <set name="{DEPLOY_TIME}">
        <function><sum><property>simulation/sim-time-sec</property><property>{DEPLOY_DELAY}</property></sum></function>
      </set>
    </event>
    <event name="deploy">
      <condition>simulation/sim-time-sec ge {DEPLOY_TIME}</condition>
      <set name={quoteattr(command)} value="1"/>
    </event>"""


def _main_events(first, main, main_height_agl_ft, release_first):
    """The events of a second canopy deployed at a height, and of the first one's cut-away."""
    events = f"""
    <event name="automatic activation device">
      <condition>position/h-agl-ft le {main_height_agl_ft:.6g}</condition>
      <set name={quoteattr(f"{main}/{DEPLOY}")} value="1"/>
    </event>"""
    if release_first:
        # Cut away only a first canopy that was deployed (at a main height reached before it deploys, it stays packed).
        events += f"""
    <event name="release of the first canopy">
      <condition>
        position/h-agl-ft le {main_height_agl_ft:.6g}
        {escape(f"{first}/{DEPLOY}")} ge 0.5
      </condition>
      <set name={quoteattr(f"{first}/{RELEASE}")} value="1"/>
    </event>"""
    return events


#: JSBSim's complaint about an attribute that is not a number, and the text it got.
NOT_A_NUMBER = re.compile(r"Expecting a numeric attribute value, but got: (\S*)")


def where_not_a_number(message, root, script):
    """Where the attribute JSBSim could not read as a number stands: ``file:line: the line`` (the run script, its
    model's folder and the root's systems/ searched), for the load error to name it; '' when the message is
    another or nothing is found.

    JSBSim says only "Expecting a numeric attribute value, but got: nan", without the file, the element or the
    property it belongs to.
    """
    found = NOT_A_NUMBER.search(message)
    if not found:
        return ""
    attribute = re.compile(r'=\s*["\']\s*' + re.escape(found.group(1)) + r'\s*["\']')
    model = re.search(r'<use\s+aircraft\s*=\s*["\']([^"\']+)', Path(script).read_text(errors="replace"))
    files = [Path(script)]
    for folder in ([Path(root) / "aircraft" / model.group(1)] if model else []) + [Path(root) / "systems"]:
        files += sorted(folder.rglob("*.xml")) if folder.is_dir() else []
    places = [f"{path}:{number}: {line.strip()}" for path in files
              for number, line in enumerate(path.read_text(errors="replace").splitlines(), start=1)
              if attribute.search(line)]
    return (" - at " + "; ".join(places[:3])) if places else ""
