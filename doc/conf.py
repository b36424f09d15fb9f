# Sphinx configuration of the SPHDEM manual (doc/*.rst, LAMMPS manual layout).
#
#   sphinx-build -W --keep-going -n -b html doc build/doc/html     (or: cmake --build build --target doc)
#
# Works with the Sphinx of Debian 12 (python3-sphinx 5.3) and needs no network. Three things
# the LAMMPS manual gets from its own tree are provided here: a lexer for '.. code-block:: LAMMPS',
# external links for ':doc:' references to LAMMPS's pages, and a check of the section order.
import os
import re

from pygments.lexer import RegexLexer
from pygments.token import Comment, Keyword, Name, Number, Operator, String, Text
from sphinx.util import logging

project = 'SPHDEM'
author = 'the SPHDEM developers'
copyright = 'SPHDEM developers; model of Komoróczi, Abe & Urai (2013)'
# version: the project(... VERSION x.y.z ...) line of the top CMakeLists.txt
with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'CMakeLists.txt')) as _f:
    _m = re.search(r'project\(SPHDEM\s+VERSION\s+([0-9.]+)', _f.read())
version = release = _m.group(1) if _m else ''
language = 'en'
root_doc = 'index'
exclude_patterns = ['_build']
highlight_language = 'none'
nitpicky = True

# Debian's python3-sphinx-rtd-theme if installed, else Sphinx's builtin alabaster
try:
    import sphinx_rtd_theme  # noqa: F401
    html_theme = 'sphinx_rtd_theme'
except ImportError:
    html_theme = 'alabaster'
html_title = f'SPHDEM {version} manual'

LAMMPS_DOCS = 'https://docs.lammps.org/'


class LAMMPSLexer(RegexLexer):
    """Small lexer for LAMMPS input: comments, the command word, variables, strings, numbers."""
    name = 'LAMMPS'
    aliases = ['lammps']
    tokens = {
        'root': [
            (r'\s+', Text),
            (r'#.*?$', Comment.Single),
            (r'^([A-Za-z_][\w/]*)', Keyword),              # the command starts the line
            (r'\$\{[^}]*\}|\$\([^)]*\)|\$\w|v_\w+|[cf]_\w+(\[[0-9*]+\])?', Name.Variable),
            (r'"[^"\n]*"?|\'[^\'\n]*\'?', String),
            (r'[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?(?![\w.])', Number),
            (r'&$|[*=<>!+\-/^]', Operator),
            (r'[\w./\[\]:-]+', Text),
            (r'.', Text),                                   # never an error token
        ],
    }


# sections of a style page, in the LAMMPS manual's order
SECTIONS = ['Syntax', 'Examples', 'Description', 'Restart info', 'Restrictions',
            'Related commands', 'Default']
logger = logging.getLogger(__name__)


def check_sections(app, docname, source):
    """Warn (an error under -W) when a pair_*/fix_* page's sections differ from SECTIONS."""
    if not re.match(r'(pair|fix)_', docname):
        return
    lines = source[0].splitlines()
    found = [lines[i - 1].strip() for i in range(1, len(lines))
             if re.fullmatch(r'"{3,}', lines[i].strip()) and lines[i - 1].strip()]
    if found != SECTIONS:
        logger.warning('sections %s, expected %s', found, SECTIONS, location=docname)


def lammps_doc_link(app, env, node, contnode):
    """':doc:' to a page that is not ours: link it to the LAMMPS manual.

    With -D sphdem_lammps_doc=<LAMMPS tree>/doc/src (doc.cmake passes it) the page must exist
    there; otherwise (a typo) the reference stays unresolved and Sphinx warns."""
    if node.get('reftype') != 'doc':
        return None
    name = os.path.basename(node['reftarget'])
    src = app.config.sphdem_lammps_doc
    if src and not os.path.exists(os.path.join(src, name + '.rst')):
        return None
    from docutils import nodes
    ref = nodes.reference('', '', internal=False, refuri=f'{LAMMPS_DOCS}{name}.html')
    ref += contnode
    return ref


def setup(app):
    app.add_config_value('sphdem_lammps_doc', '', 'env')
    app.add_lexer('LAMMPS', LAMMPSLexer)
    app.connect('source-read', check_sections)
    app.connect('missing-reference', lammps_doc_link)
    return {'parallel_read_safe': True, 'parallel_write_safe': True}
