// The page `surfmaps view`, `surfmaps preview --viewer three` and `surfmaps validate --viewer
// three` load (surfmaps/render/browser.py serves it on 127.0.0.1 with job.json beside it).
//
// job.json: { mode: "view" | "preview" | "validate" | "textures", asset: URL, size: [w, h],
//   world: 4x4 row-major matrix from glTF's frame into surfmaps' z-up preview world,
//   cameras: [{ position, target, up, fov_deg }], lights: [{ position, diffuse, ambient }],
//   frames: frames timed per picture, plugin: false to load without the plugin,
//   assets: [URL] (textures mode: the glTF/.ktx2 files to read, default [asset]) }
// Results go back by POST: /log (console messages), /data/NAME (raw bytes), /done (a JSON
// summary). Float outputs are Float32Array rows bottom first, as WebGL reads them.
// KTX2 textures (KHR_texture_basisu, or a bare .ktx2 in textures mode) go through KTX2Loader,
// its Basis Universal transcoder (basis_transcoder.js/.wasm) loaded from beside this file.

import {
	AmbientLight,
	Color,
	FloatType,
	GLSL3,
	Group,
	Matrix4,
	Mesh,
	NearestFilter,
	NearestMipmapNearestFilter,
	NoToneMapping,
	OrthographicCamera,
	PerspectiveCamera,
	PlaneGeometry,
	PointLight,
	RGBAFormat,
	Scene,
	ShaderMaterial,
	SRGBColorSpace,
	UnsignedByteType,
	Vector2,
	Vector3,
	WebGLRenderer,
	WebGLRenderTarget,
	REVISION,
} from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { KTX2Loader } from 'three/examples/jsm/loaders/KTX2Loader.js';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import * as mikktspace from 'mikktspace';
import { DEBUG_ENTRY, DEBUG_MAP, DEBUG_OFF, DEBUG_TRACE, DEBUG_VIEW, SurfmapsParallaxExtension } from './index.js';

function post( path, body, type = 'application/json' ) {

	return fetch( path, { method: 'POST', body, headers: { 'Content-Type': type } } );

}

// Every console warning and error (and uncaught exception) goes to the harness, which fails a
// validation on any.
const pendingLogs = [];
for ( const level of [ 'warn', 'error' ] ) {

	const original = console[ level ].bind( console );
	console[ level ] = ( ...args ) => {

		original( ...args );
		pendingLogs.push( post( '/log', JSON.stringify( { level, text: args.map( String ).join( ' ' ) } ) ) );

	};

}

window.addEventListener( 'error', ( event ) => console.error( 'uncaught: ' + event.message ) );
window.addEventListener( 'unhandledrejection', ( event ) => console.error( 'unhandled rejection: ' + ( event.reason && event.reason.stack || event.reason ) ) );

function surfmapsCamera( spec, aspect ) {

	const camera = new PerspectiveCamera( spec.fov_deg, aspect, 0.01, 100 );
	camera.position.fromArray( spec.position );
	camera.up.fromArray( spec.up );
	camera.lookAt( new Vector3().fromArray( spec.target ) );
	camera.updateMatrixWorld();
	return camera;

}

function addLights( scene, lights ) {

	// surfmaps' point lights, as three.js lights: Lambert's 1/pi folded into the intensity and
	// no distance falloff (the preview attenuates by its own coefficients; a picture, not a check).
	const ambient = new Color( 0, 0, 0 );
	for ( const spec of lights ) {

		const light = new PointLight( new Color().fromArray( spec.diffuse ), Math.PI, 0, 0 );
		light.position.fromArray( spec.position );
		scene.add( light );
		ambient.add( new Color().fromArray( spec.ambient ) );

	}

	scene.add( new AmbientLight( ambient, Math.PI ) );

}

// One KTX2Loader for the page (main makes it once the renderer exists: detectSupport picks the
// transcode target from the context's compressed-texture extensions).
let ktx2Loader = null;

async function loadAsset( job, options ) {

	const loader = new GLTFLoader().setKTX2Loader( ktx2Loader );
	let plugin = null;
	if ( job.plugin !== false ) loader.register( ( parser ) => ( plugin = new SurfmapsParallaxExtension( parser, { mikktspace, ...options } ) ) );
	const gltf = await loader.loadAsync( job.asset );
	const root = new Group();
	root.matrixAutoUpdate = false;
	root.matrix.copy( new Matrix4().fromArray( job.world ).transpose() );
	root.add( gltf.scene );
	return { gltf, root, plugin };

}

// How many of the scene's material textures three.js made from each kind of image, by the glTF
// image's MIME type ("image/ktx2" where it used KHR_texture_basisu's source; a texture and its
// clones count once).
function textureImages( root ) {

	const seen = new Set();
	const counts = {};
	root.traverse( ( object ) => {

		for ( const material of [].concat( object.material || [] ) ) {

			for ( const value of Object.values( material ) ) {

				if ( ! value || ! value.isTexture || seen.has( value.source ) ) continue;
				seen.add( value.source );
				const kind = value.userData.mimeType || 'unknown';
				counts[ kind ] = ( counts[ kind ] || 0 ) + 1;

			}

		}

	} );
	return counts;

}

function median( values ) {

	const sorted = [ ...values ].sort( ( a, b ) => a - b );
	return sorted[ Math.floor( sorted.length / 2 ) ];

}

// Median wall clock of draw + a one-pixel read-back (which waits for the frame: Chromium's
// gl.finish() returns before its GPU process has drawn), after a warm-up frame that compiles.
function timedRender( renderer, scene, camera, frames ) {

	const gl = renderer.getContext();
	const pixel = new Uint8Array( 4 );
	const sync = () => gl.readPixels( 0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel );
	renderer.render( scene, camera );
	sync();
	const times = [];
	for ( let i = 0; i < frames; i ++ ) {

		const start = performance.now();
		renderer.render( scene, camera );
		sync();
		times.push( performance.now() - start );

	}

	return median( times );

}

// The texels WebGL holds for a texture, row 0 = the image's top row (three.js uploads glTF
// images top row first): what the plugin's trace really samples.
function readTexels( renderer, texture ) {

	const width = texture.image.width;
	const height = texture.image.height;
	const target = new WebGLRenderTarget( width, height, { type: FloatType, format: RGBAFormat, depthBuffer: false } );
	const material = new ShaderMaterial( {
		glslVersion: GLSL3,
		uniforms: { source: { value: texture } },
		vertexShader: 'void main() { gl_Position = vec4( position.xy * 2.0, 0.0, 1.0 ); }',
		fragmentShader: 'uniform sampler2D source; out vec4 colour;\n'
			+ 'void main() { colour = texelFetch( source, ivec2( gl_FragCoord.xy ), 0 ); }',
	} );
	const scene = new Scene();
	scene.add( new Mesh( new PlaneGeometry( 1, 1 ), material ) );
	renderer.setRenderTarget( target );
	renderer.render( scene, new OrthographicCamera() );
	const pixels = new Float32Array( width * height * 4 );
	renderer.readRenderTargetPixels( target, 0, 0, width, height, pixels );
	renderer.setRenderTarget( null );
	target.dispose();
	material.dispose();
	return { width, height, pixels };

}

async function validate( job, renderer ) {

	const { root, plugin } = await loadAsset( job, { mipmaps: false } );
	const scene = new Scene();
	scene.add( root );
	addLights( scene, job.lights );
	const [ width, height ] = job.size;
	const target = new WebGLRenderTarget( width, height, { type: FloatType, format: RGBAFormat } );
	const pixels = new Float32Array( width * height * 4 );
	renderer.setClearColor( 0x000000, 0 );
	for ( const [ index, spec ] of job.cameras.entries() ) {

		const camera = surfmapsCamera( spec, width / height );
		for ( const mode of [ DEBUG_TRACE, DEBUG_ENTRY, DEBUG_VIEW, DEBUG_MAP ] ) {

			plugin.setDebug( mode );
			renderer.setRenderTarget( target );
			renderer.clear();
			renderer.render( scene, camera );
			renderer.readRenderTargetPixels( target, 0, 0, width, height, pixels );
			await post( `/data/view${index}_pass${mode}`, pixels, 'application/octet-stream' );

		}

	}

	plugin.setDebug( DEBUG_OFF );
	renderer.setRenderTarget( null );
	const records = [];
	for ( const record of plugin.records ) {

		const texels = readTexels( renderer, record.uniforms.u_surface_map.value );
		await post( `/data/surface${record.part}`, texels.pixels, 'application/octet-stream' );
		records.push( { part: record.part, material: record.gltfMaterial, name: record.name,
			method: record.method, bounds: record.bounds, width: texels.width, height: texels.height } );

	}

	return { records };

}

async function preview( job, renderer ) {

	const { root, plugin } = await loadAsset( job, {} );
	const scene = new Scene();
	scene.add( root );
	addLights( scene, job.lights );
	const [ width, height ] = job.size;
	const camera = surfmapsCamera( job.cameras[ 0 ], width / height );
	renderer.setClearColor( 0x000000, 0 ); // alpha = coverage
	const frameMs = timedRender( renderer, scene, camera, job.frames );
	const gl = renderer.getContext();
	const pixels = new Uint8Array( width * height * 4 );
	gl.readPixels( 0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels );
	await post( '/data/colour', pixels, 'application/octet-stream' );
	const records = plugin ? plugin.records : [];
	return { frame_ms: frameMs, materials: records.map( ( r ) => ( { name: r.name, method: r.method } ) ),
		texture_images: textureImages( root ) };

}

async function view( job, renderer ) {

	const { root, plugin } = await loadAsset( job, {} );
	const scene = new Scene();
	scene.add( root );
	addLights( scene, job.lights );
	const camera = surfmapsCamera( job.cameras[ 0 ], window.innerWidth / window.innerHeight );
	const controls = new OrbitControls( camera, renderer.domElement );
	controls.target.fromArray( job.cameras[ 0 ].target );
	controls.update();
	const panel = document.getElementById( 'panel' );
	// The key light (the first), turned about the target: azimuth about the world's z (up), then
	// elevation above the target's horizon.
	const key = scene.children.find( ( child ) => child.isPointLight );
	const target = new Vector3().fromArray( job.cameras[ 0 ].target );
	const offset = key ? key.position.clone().sub( target ) : new Vector3( 0, 0, 1 );
	const radius = offset.length();
	const angles = { azimuth: Math.atan2( offset.x, - offset.y ) * 180 / Math.PI,
		elevation: Math.asin( offset.z / radius ) * 180 / Math.PI };
	for ( const [ name, low, high ] of [ [ 'azimuth', - 180, 180 ], [ 'elevation', - 10, 90 ] ] ) {

		const label = document.createElement( 'label' );
		label.textContent = ` light ${name} `;
		const slider = document.createElement( 'input' );
		Object.assign( slider, { type: 'range', min: low, max: high, value: angles[ name ] } );
		slider.addEventListener( 'input', () => {

			angles[ name ] = Number( slider.value );
			if ( ! key ) return;
			const a = angles.azimuth * Math.PI / 180;
			const e = angles.elevation * Math.PI / 180;
			key.position.set( Math.sin( a ) * Math.cos( e ), - Math.cos( a ) * Math.cos( e ), Math.sin( e ) )
				.multiplyScalar( radius ).add( target );

		} );
		label.append( slider );
		panel.append( label );

	}

	for ( const record of plugin.records ) {

		const row = document.createElement( 'div' );
		const toggle = document.createElement( 'input' );
		toggle.type = 'checkbox';
		toggle.checked = true;
		const original = record.material.onBeforeCompile;
		const defines = { ...record.material.defines };
		toggle.addEventListener( 'change', () => {

			// off: the material as three.js made it (its plain normal map)
			record.material.onBeforeCompile = toggle.checked ? original : () => {};
			record.material.defines = toggle.checked ? { ...defines } : {};
			record.material.customProgramCacheKey = () => ( toggle.checked ? 'surfmaps' : 'plain' );
			record.material.needsUpdate = true;

		} );
		row.append( toggle, ` ${record.name}: ${record.method}` );
		for ( const name of [ 'u_min_steps', 'u_max_steps' ] ) {

			const uniform = record.uniforms[ name ];
			if ( ! uniform ) continue;
			const steps = document.createElement( 'input' );
			Object.assign( steps, { type: 'number', min: 1, max: 256, value: uniform.value, title: name } );
			steps.addEventListener( 'input', () => {

				uniform.value = Math.max( 1, Math.min( 256, Math.round( Number( steps.value ) ) || 1 ) );

			} );
			row.append( ` ${name.slice( 2 )} `, steps );

		}

		panel.append( row );

	}

	renderer.setAnimationLoop( () => {

		// follow the window (checked every frame: a resize can come before any listener would)
		const size = renderer.getSize( new Vector2() );
		if ( size.x !== window.innerWidth || size.y !== window.innerHeight ) {

			renderer.setSize( window.innerWidth, window.innerHeight );
			camera.aspect = window.innerWidth / window.innerHeight;
			camera.updateProjectionMatrix();

		}

		controls.update();
		renderer.render( scene, camera );

	} );
	return { materials: plugin.records.map( ( r ) => ( { name: r.name, method: r.method } ) ),
		texture_images: textureImages( root ) };

}

// --- textures: every level of every texture, as the GPU holds it ---------------------------

const FORMAT_NAMES = Object.fromEntries( Object.entries( KTX2Loader.EngineFormat ).map( ( [ name, value ] ) => [ value, name ] ) );
const TYPE_NAMES = Object.fromEntries( Object.entries( KTX2Loader.EngineType ).map( ( [ name, value ] ) => [ value, name ] ) );

// [{ index, texture }] of an asset: a bare .ktx2 through KTX2Loader, else every texture of the
// glTF as GLTFLoader (with the KTX2Loader) makes it (null where it made none).
async function assetTextures( url ) {

	if ( url.toLowerCase().endsWith( '.ktx2' ) ) {

		const texture = await ktx2Loader.loadAsync( url );
		texture.userData.mimeType = 'image/ktx2';
		return [ { index: 0, texture } ];

	}

	const gltf = await new GLTFLoader().setKTX2Loader( ktx2Loader ).loadAsync( url );
	const count = ( gltf.parser.json.textures || [] ).length;
	return Promise.all( Array.from( { length: count }, async ( _, index ) =>
		( { index, texture: await gltf.parser.getDependency( 'texture', index ) } ) ) );

}

// [width, height] of each mip level: a compressed (or data) texture's own mipmaps, else the
// full chain WebGL generates for an image.
function textureLevels( texture ) {

	if ( texture.mipmaps && texture.mipmaps.length ) return texture.mipmaps.map( ( m ) => [ m.width, m.height ] );
	const { width, height } = texture.image;
	const count = texture.generateMipmaps ? Math.floor( Math.log2( Math.max( width, height ) ) ) + 1 : 1;
	return Array.from( { length: count }, ( _, i ) => [ Math.max( 1, width >> i ), Math.max( 1, height >> i ) ] );

}

// Level `level` of `texture` as the GPU samples it: a quad into an RGBA8 target of the level's
// size, textureLod at texel centres with NEAREST filtering, read back (row 0 = the texture's
// first row, the image's top as glTF and KTX2 store it: three.js does not flip either).
function sampleLevel( renderer, sampler, texture, level, width, height ) {

	const target = new WebGLRenderTarget( width, height, { type: UnsignedByteType, format: RGBAFormat, depthBuffer: false } );
	sampler.material.uniforms.source.value = texture;
	sampler.material.uniforms.level.value = level;
	sampler.material.uniforms.size.value.set( width, height );
	renderer.setRenderTarget( target );
	renderer.render( sampler.scene, sampler.camera );
	const pixels = new Uint8Array( width * height * 4 );
	renderer.readRenderTargetPixels( target, 0, 0, width, height, pixels );
	renderer.setRenderTarget( null );
	target.dispose();
	return pixels;

}

async function textures( job, renderer ) {

	const material = new ShaderMaterial( {
		glslVersion: GLSL3,
		uniforms: { source: { value: null }, level: { value: 0 }, size: { value: new Vector2() } },
		vertexShader: 'void main() { gl_Position = vec4( position.xy * 2.0, 0.0, 1.0 ); }',
		fragmentShader: 'uniform sampler2D source; uniform float level; uniform vec2 size; out vec4 colour;\n'
			+ 'void main() { colour = textureLod( source, gl_FragCoord.xy / size, level ); }',
	} );
	const quad = new Mesh( new PlaneGeometry( 1, 1 ), material );
	quad.frustumCulled = false;
	const sampler = { material, scene: new Scene().add( quad ), camera: new OrthographicCamera() };
	const assets = [];
	for ( const [ a, url ] of ( job.assets || [ job.asset ] ).entries() ) {

		const records = [];
		for ( const { index, texture } of await assetTextures( url ) ) {

			if ( ! texture ) {

				records.push( { index, loaded: false } );
				continue;

			}

			const levels = textureLevels( texture );
			texture.minFilter = NearestMipmapNearestFilter;
			texture.magFilter = NearestFilter;
			texture.needsUpdate = true;
			for ( const [ level, [ width, height ] ] of levels.entries() ) {

				const pixels = sampleLevel( renderer, sampler, texture, level, width, height );
				await post( `/data/a${a}_t${index}_l${level}`, pixels, 'application/octet-stream' );

			}

			records.push( { index, loaded: true, compressed: !! texture.isCompressedTexture,
				format: FORMAT_NAMES[ texture.format ] ?? String( texture.format ),
				type: TYPE_NAMES[ texture.type ] ?? String( texture.type ),
				colorSpace: texture.colorSpace, mimeType: texture.userData.mimeType ?? null,
				name: texture.name, levels } );
			texture.dispose();

		}

		assets.push( { url, textures: records } );

	}

	material.dispose();
	const gl = renderer.getContext();
	return { assets, ktx2_support: ktx2Loader.workerConfig,
		compressed_extensions: gl.getSupportedExtensions().filter( ( name ) => /compressed|bptc|rgtc/i.test( name ) ) };

}

async function main() {

	const job = await ( await fetch( 'job.json' ) ).json();
	const interactive = job.mode === 'view';
	const [ width, height ] = interactive ? [ window.innerWidth, window.innerHeight ] : job.size;
	const renderer = new WebGLRenderer( { antialias: false, preserveDrawingBuffer: ! interactive } );
	renderer.setPixelRatio( 1 );
	renderer.setSize( width, height );
	renderer.toneMapping = NoToneMapping;
	renderer.outputColorSpace = SRGBColorSpace;
	document.body.append( renderer.domElement );
	// Two workers at most: each compiles the transcoder's wasm (the page's textures are few).
	ktx2Loader = new KTX2Loader().setTranscoderPath( './' ).setWorkerLimit( 2 ).detectSupport( renderer );
	const run = { view, preview, validate, textures }[ job.mode ];
	const summary = await run( job, renderer );
	await Promise.all( pendingLogs );
	await post( '/done', JSON.stringify( { ok: true, three: REVISION, renderer: rendererName( renderer ), ...summary } ) );

}

function rendererName( renderer ) {

	const gl = renderer.getContext();
	const info = gl.getExtension( 'WEBGL_debug_renderer_info' );
	return info ? gl.getParameter( info.UNMASKED_RENDERER_WEBGL ) : gl.getParameter( gl.RENDERER );

}

main().catch( async ( error ) => {

	console.error( 'surfmaps viewer: ' + ( error && error.stack || error ) );
	await Promise.all( pendingLogs );
	await post( '/done', JSON.stringify( { ok: false, error: String( error && error.message || error ) } ) );

} );
