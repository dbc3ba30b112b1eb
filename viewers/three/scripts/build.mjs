// Bundle the viewer page (src/app.js: the plugin, GLTFLoader, OrbitControls and three.js from
// package-lock.json) into surfmaps/render/three/viewer.js, the package data `surfmaps view`,
// `preview --viewer three` and `validate --viewer three` serve. Run: npm ci && npm run build
// (node scripts/build.mjs DIR writes into DIR instead: tests/test_viewer_three.py rebuilds the
// bundle there and compares it with the committed one).
import { build } from 'esbuild';
import { copyFileSync, readFileSync, renameSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname( fileURLToPath( import.meta.url ) );
const out = process.argv[ 2 ] || join( here, '..', '..', '..', 'surfmaps', 'render', 'three' );
const three = JSON.parse( readFileSync( join( here, '..', 'node_modules', 'three', 'package.json' ), 'utf8' ) );
const temporary = join( out, '.viewer.js.tmp' );
await build( {
	entryPoints: [ join( here, '..', 'src', 'app.js' ) ],
	bundle: true,
	minify: true,
	format: 'esm',
	target: 'es2020',
	legalComments: 'none',
	banner: { js: `// surfmaps three.js viewer: the SURFMAPS_parallax plugin with three.js ${three.version} (MIT, LICENSE-three.txt). Built by viewers/three/scripts/build.mjs.` },
	outfile: temporary,
} );
renameSync( temporary, join( out, 'viewer.js' ) );
copyFileSync( join( here, '..', 'node_modules', 'three', 'LICENSE' ), join( out, 'LICENSE-three.txt' ) );
writeFileSync( join( out, 'three-version.txt' ), three.version + '\n' );
