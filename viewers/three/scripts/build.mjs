// Bundle the viewer page (src/app.js: the plugin, GLTFLoader, KTX2Loader, OrbitControls, three.js
// and npm mikktspace from package-lock.json) into surfmaps/render/three/viewer.js, the package
// data `surfmaps view`, `preview --viewer three` and `validate --viewer three` serve, with the
// Basis Universal transcoder beside it. Run: npm ci && npm run build
// (node scripts/build.mjs DIR writes into DIR instead: tests/test_viewer_three.py rebuilds the
// bundle there and compares it with the committed one).
import { build } from 'esbuild';
import { copyFileSync, readFileSync, renameSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname( fileURLToPath( import.meta.url ) );
const out = process.argv[ 2 ] || join( here, '..', '..', '..', 'surfmaps', 'render', 'three' );
const three = JSON.parse( readFileSync( join( here, '..', 'node_modules', 'three', 'package.json' ), 'utf8' ) );
const temporary = join( out, '.viewer.js.tmp' );

// npm mikktspace is a wasm-pack "bundler" build (an ES-module import of its .wasm, which
// imports back from its JS glue). esbuild has no such loader: this plugin makes the .wasm a
// module that instantiates the embedded bytes synchronously, its imports forwarded lazily to
// the glue (the cycle is evaluated wasm first) and its exports listed from the binary.
const wasmModules = {
	name: 'wasm-bundler-target',
	setup( builder ) {

		builder.onResolve( { filter: /\.wasm$/ }, ( args ) => ( { path: resolve( args.resolveDir, args.path ), namespace: 'wasm-module' } ) );
		builder.onLoad( { filter: /.*/, namespace: 'wasm-module' }, ( args ) => {

			const module = new WebAssembly.Module( readFileSync( args.path ) );
			const imports = WebAssembly.Module.imports( module );
			const glue = [ ...new Set( imports.map( ( entry ) => entry.module ) ) ];
			const lines = glue.map( ( name, i ) => `import * as glue${i} from ${JSON.stringify( name )};` );
			lines.push( `import bytes from ${JSON.stringify( args.path + '?binary' )};` );
			lines.push( 'const imports = {};' );
			for ( const entry of imports ) {

				const i = glue.indexOf( entry.module );
				lines.push( `( imports[ ${JSON.stringify( entry.module )} ] ??= {} )[ ${JSON.stringify( entry.name )} ] = ( ...a ) => glue${i}[ ${JSON.stringify( entry.name )} ]( ...a );` );

			}

			lines.push( 'const instance = new WebAssembly.Instance( new WebAssembly.Module( bytes ), imports );' );
			for ( const entry of WebAssembly.Module.exports( module ) ) lines.push( `export const ${entry.name} = instance.exports.${entry.name};` );
			return { contents: lines.join( '\n' ), resolveDir: dirname( args.path ), loader: 'js' };

		} );
		builder.onResolve( { filter: /\.wasm\?binary$/ }, ( args ) => ( { path: args.path.replace( /\?binary$/, '' ), namespace: 'wasm-bytes' } ) );
		builder.onLoad( { filter: /.*/, namespace: 'wasm-bytes' }, ( args ) => ( { contents: readFileSync( args.path ), loader: 'binary' } ) );

	},
};
await build( {
	entryPoints: [ join( here, '..', 'src', 'app.js' ) ],
	bundle: true,
	minify: true,
	format: 'esm',
	target: 'es2020',
	legalComments: 'none',
	plugins: [ wasmModules ],
	banner: { js: `// surfmaps three.js viewer: the SURFMAPS_parallax plugin with three.js ${three.version} (MIT, LICENSE-three.txt) and npm mikktspace (MIT, LICENSE-mikktspace.txt); basis_transcoder.js/.wasm beside it are Basis Universal's (Apache-2.0, LICENSE-basis_transcoder.txt). Built by viewers/three/scripts/build.mjs.` },
	outfile: temporary,
} );
renameSync( temporary, join( out, 'viewer.js' ) );
copyFileSync( join( here, '..', 'node_modules', 'three', 'LICENSE' ), join( out, 'LICENSE-three.txt' ) );
copyFileSync( join( here, '..', 'node_modules', 'mikktspace', 'LICENSE' ), join( out, 'LICENSE-mikktspace.txt' ) );
writeFileSync( join( out, 'three-version.txt' ), three.version + '\n' );
// KTX2Loader's Basis Universal transcoder as three.js ships it (Apache-2.0: its licence text,
// from basis_universal, is committed in licenses/), loaded by the page from beside viewer.js.
const basis = join( here, '..', 'node_modules', 'three', 'examples', 'jsm', 'libs', 'basis' );
for ( const name of [ 'basis_transcoder.js', 'basis_transcoder.wasm' ] ) copyFileSync( join( basis, name ), join( out, name ) );
copyFileSync( join( here, '..', 'licenses', 'LICENSE-basis_universal.txt' ), join( out, 'LICENSE-basis_transcoder.txt' ) );
