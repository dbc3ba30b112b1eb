// three.js GLTFLoader plugin for the SURFMAPS_parallax glTF extension (docs/gltf-extension.md):
//
//   import { SurfmapsParallaxExtension } from 'surfmaps-three';
//   loader.register( ( parser ) => new SurfmapsParallaxExtension( parser ) );
//
// Every material with the extension keeps three.js' own PBR shading (MeshStandardMaterial /
// MeshPhysicalMaterial) and is patched with onBeforeCompile: the method the asset names traces
// the view ray in the normal texture's uv (its height in that texture's alpha), the traced uv
// moves every texture map on the same uv set (each through its own KHR_texture_transform), the
// mapped normal comes from the traced texel, and soft self-shadows scale each three.js light
// where the material asks. The method GLSL is surfmaps' own shader text (./generated.js, made
// from surfmaps/render/shaders/surfmaps.frag.glsl); a material without the extension is left
// exactly as three.js made it.

import {
	ImageBitmapLoader,
	LinearFilter,
	NearestFilter,
	ShaderChunk,
	Texture,
	Vector4,
} from 'three';
import { computeMikkTSpaceTangents } from 'three/examples/jsm/utils/BufferGeometryUtils.js';
import { extension, fragmentPars, parameters, variants } from './generated.js';

export const SURFMAPS_PARALLAX = extension;

// Debug outputs (option debug / setDebug): the fragment writes raw floats instead of colour.
export const DEBUG_OFF = 0;
export const DEBUG_TRACE = 1; // (u', v' (v up), ray depth, texture fetches)
export const DEBUG_ENTRY = 2; // (entry u, entry v (v up), maxmip converged flag, -part id)
export const DEBUG_VIEW = 3; // (tangent-space unit view vector, 1)
export const DEBUG_MAP = 4; // (the base colour map's uv as moved by the trace (v down), 0, 1); 0 without a map

// Texture maps of MeshStandardMaterial / MeshPhysicalMaterial whose uv the trace moves.
const MAPS = [ 'map', 'alphaMap', 'aoMap', 'emissiveMap', 'metalnessMap', 'roughnessMap',
	'bumpMap', 'lightMap', 'clearcoatMap', 'clearcoatNormalMap', 'clearcoatRoughnessMap',
	'iridescenceMap', 'iridescenceThicknessMap', 'sheenColorMap', 'sheenRoughnessMap',
	'specularColorMap', 'specularIntensityMap', 'transmissionMap', 'thicknessMap',
	'anisotropyMap' ];

function capitalised( name ) {

	return name.charAt( 0 ).toUpperCase() + name.slice( 1 );

}

function extensionOf( def ) {

	// Prefer extensions, fall back to the extras mirror (docs/gltf-extension.md).
	if ( def.extensions && def.extensions[ extension ] ) return def.extensions[ extension ];
	if ( def.extras && def.extras[ extension ] ) return def.extras[ extension ];
	return null;

}

function lookup( object, key ) {

	return key.split( '.' ).reduce( ( value, part ) => ( value == null ? undefined : value[ part ] ), object );

}

// The compiled variant (defines + uniforms) of surfmaps.plan.needs for this extension object.
function variantOf( ext ) {

	const rows = variants[ ext.method ];
	if ( rows === undefined ) return null;
	const wanted = { shadows: ext.shadows != null, silhouettes: ext.silhouettes === true,
		tolerance: ext.method === 'relief' && ext.refinementToleranceTexels != null };
	return rows.find( ( row ) => row.shadows === wanted.shadows && row.silhouettes === wanted.silhouettes
		&& row.tolerance === wanted.tolerance ) || null;

}

export class SurfmapsParallaxExtension {

	// options: mipmaps (default true: the surface map is sampled as three.js samples the normal
	// map; false: level 0 only, as surfmaps' validation renders), debug (a DEBUG_* output),
	// mikktspace (npm mikktspace's module: tangents for a primitive without TANGENT, computed
	// as surfmaps and the glTF spec compute them; without it such a primitive is left alone).
	constructor( parser, options = {} ) {

		this.parser = parser;
		this.name = extension;
		this.options = { mipmaps: true, debug: DEBUG_OFF, ...options };
		// One record per patched (material, uv bounds): { material, gltfMaterial, method, uniforms,
		// part }; part ids count from 1 and DEBUG_ENTRY writes them negated, so that no colour
		// (alpha >= 0) of a material without the extension reads as one.
		this.records = [];
		this._debug = { value: this.options.debug };

	}

	// Switch every patched material's debug output (no recompile: a uniform).
	setDebug( mode ) {

		this._debug.value = mode;

	}

	async afterRoot( result ) {

		const parser = this.parser;
		const json = parser.json;
		const patched = new Map();
		const pending = [];
		for ( const scene of result.scenes ) {

			scene.traverse( ( object ) => {

				if ( ! object.isMesh || ! object.material || Array.isArray( object.material ) ) return;
				const materialRef = parser.associations.get( object.material );
				if ( ! materialRef || materialRef.materials === undefined ) return;
				const def = json.materials[ materialRef.materials ];
				const ext = extensionOf( def );
				if ( ext === null ) return;
				const primitiveRef = parser.associations.get( object );
				let bounds = null;
				if ( primitiveRef && primitiveRef.meshes !== undefined && primitiveRef.primitives !== undefined ) {

					const primitive = json.meshes[ primitiveRef.meshes ].primitives[ primitiveRef.primitives ];
					const primExt = extensionOf( primitive );
					if ( primExt && Array.isArray( primExt.uvBounds ) ) bounds = primExt.uvBounds;

				}

				if ( ! object.geometry.attributes.tangent && this.options.mikktspace && object.material.normalMap
					&& object.material.normalMap.channel === 0 ) {

					computeMikkTSpaceTangents( object.geometry, { isReady: true, ...this.options.mikktspace } );

				}

				const problem = this._unsupported( def, ext, object );
				if ( problem ) {

					console.warn( `${extension}: material "${def.name}": ${problem}; drawn as three.js made it` );
					return;

				}

				const key = object.material.uuid + ':' + JSON.stringify( bounds );
				let record = patched.get( key );
				if ( record === undefined ) {

					const reuse = ! [ ...patched.values() ].some( ( r ) => r.source === object.material );
					const material = reuse ? object.material : object.material.clone();
					record = { source: object.material, material, gltfMaterial: materialRef.materials,
						name: def.name, method: ext.method, bounds, part: this.records.length + 1 };
					pending.push( this._patch( record, ext ) );
					patched.set( key, record );
					this.records.push( record );

				}

				object.material = record.material;

			} );

		}

		await Promise.all( pending );

	}

	_unsupported( def, ext, mesh ) {

		if ( variantOf( ext ) === null ) return `unknown method "${ext.method}" or options`;
		const normal = def.normalTexture;
		const height = ext.heightTexture || {};
		if ( ! normal ) return 'no normalTexture';
		if ( height.index !== normal.index || ( height.channel ?? 3 ) !== 3
			|| ( height.texCoord ?? 0 ) !== ( normal.texCoord ?? 0 ) ) return 'the height is not in the normal texture\'s alpha';
		if ( ! mesh.material.normalMap ) return 'three.js made no normal map';
		if ( ! mesh.geometry.attributes.tangent ) return 'the primitive has no TANGENT (surfmaps tangents writes MikkTSpace ones; or give the plugin npm mikktspace, for a normal texture on TEXCOORD_0)';
		return null;

	}

	async _patch( record, ext ) {

		const material = record.material;
		const variant = variantOf( ext );
		const uniforms = { surfmaps_debug: this._debug, surfmaps_part: { value: record.part } };
		for ( const row of parameters ) {

			if ( ! variant.uniforms.includes( row.uniform ) ) continue;
			let value = lookup( ext, row.key );
			// bias: absent = -scale / 2 (docs/gltf-extension.md; surfmaps.materials.Material.effective_bias)
			if ( value === undefined && row.key === 'bias' ) value = - ext.scale / 2;
			uniforms[ row.uniform ] = { value };

		}

		if ( variant.uniforms.includes( 'u_uv_bounds' ) ) {

			// uvBounds are in glTF's v-down convention; the shader compares v up.
			const b = record.bounds || [ 0, 1, 0, 1 ];
			uniforms.u_uv_bounds = { value: new Vector4( b[ 0 ], b[ 1 ], 1 - b[ 3 ], 1 - b[ 2 ] ) };

		}

		let surface = material.normalMap;
		if ( ! this.options.mipmaps ) {

			surface = surface.clone();
			surface.generateMipmaps = false;
			surface.minFilter = LinearFilter;
			surface.needsUpdate = true;

		}

		uniforms.u_surface_map = { value: surface };
		if ( variant.pyramid ) uniforms.u_height_pyramid = { value: await this._pyramid( ext.maxPyramid ) };
		record.uniforms = uniforms;
		material.defines = { ...( material.defines || {} ), ...variant.defines };
		const maps = MAPS.filter( ( name ) => material[ name ] && material[ name ].channel === material.normalMap.channel );
		material.onBeforeCompile = ( shader ) => {

			Object.assign( shader.uniforms, uniforms );
			shader.vertexShader = patchVertex( shader.vertexShader );
			shader.fragmentShader = patchFragment( shader.fragmentShader, maps );

		};

		material.customProgramCacheKey = () => 'surfmaps:' + maps.join( ',' );
		material.needsUpdate = true;

	}

	_pyramid( info ) {

		// A max-height pyramid atlas (surfmaps.pyramid.atlas/2): read with texelFetch only.
		const url = info.uri.startsWith( 'data:' ) ? info.uri : ( this.parser.options.path || '' ) + info.uri;
		const loader = new ImageBitmapLoader();
		loader.setOptions( { premultiplyAlpha: 'none', imageOrientation: 'none' } );
		return new Promise( ( resolve, reject ) => loader.load( url, ( bitmap ) => {

			const texture = new Texture( bitmap );
			texture.generateMipmaps = false;
			texture.minFilter = NearestFilter;
			texture.magFilter = NearestFilter;
			texture.flipY = false;
			texture.needsUpdate = true;
			resolve( texture );

		}, undefined, reject ) );

	}

}

function replaceOnce( text, search, replacement ) {

	if ( ! text.includes( search ) ) throw new Error( `${extension}: three.js shader has no "${search}"` );
	return text.replace( search, replacement );

}

function patchVertex( source ) {

	source = replaceOnce( source, 'void main() {', 'varying float vSurfmapsTangentW;\nvoid main() {' );
	return replaceOnce( source, '#include <normal_vertex>',
		'#include <normal_vertex>\n#ifdef USE_TANGENT\n\tvSurfmapsTangentW = tangent.w;\n#endif' );

}

function patchFragment( source, maps ) {

	const pars = [
		'varying float vSurfmapsTangentW;',
		'uniform int surfmaps_debug;',
		'uniform float surfmaps_part;',
		'uniform mat3 normalMapTransform;',
		...maps.map( ( name ) => `uniform mat3 ${name}Transform;` ),
		fragmentPars,
		'vec2 surfmaps_entry_uv;',
		'vec2 surfmaps_uv;',
		'vec3 surfmaps_normal;',
		'float surfmaps_depth;',
		'vec4 surfmaps_texel;',
		'mat3 surfmaps_tbn;',
		'bool surfmaps_tbn_ok;',
		'void surfmaps_shadow( inout IncidentLight light ) {',
		'#if defined( SOFT_SHADOWS ) || defined( MAXMIP_SHADOWS )',
		'\tif ( surfmaps_debug != 0 || ! surfmaps_tbn_ok ) return;',
		'#ifdef MAXMIP_SHADOWS',
		'\tlight.color *= maxmip_soft_shadow( surfmaps_uv, surfmaps_texel.a, light.direction * surfmaps_tbn );',
		'#else',
		'\tlight.color *= soft_shadow( surfmaps_uv, surfmaps_texel.a, light.direction * surfmaps_tbn );',
		'#endif',
		'#endif',
		'}',
	].join( '\n' );
	// The trace, before the first texture read; then every map on the normal map's uv set reads
	// at its own uv moved by the traced offset: d_map = A_map A_normal^-1 d_normal (A = the
	// linear part of each map's KHR_texture_transform).
	const trace = [
		'surfmaps_entry_uv = vec2( vNormalMapUv.x, 1.0 - vNormalMapUv.y );',
		'{',
		'\tvec3 surfmaps_n = normalize( vNormal );',
		'#ifdef DOUBLE_SIDED',
		'\tsurfmaps_n *= gl_FrontFacing ? 1.0 : - 1.0;',
		'#endif',
		'\tsurfmaps_uv = surfmaps_entry_uv;',
		'\tsurfmaps_normal = surfmaps_n;',
		'\tsurfmaps_depth = 0.0;',
		'\tsurfmaps_surface( surfmaps_entry_uv, vec4( vTangent, vSurfmapsTangentW ), surfmaps_n,',
		'\t\tnormalize( vViewPosition ), surfmaps_uv, surfmaps_normal, surfmaps_depth, surfmaps_texel,',
		'\t\tsurfmaps_tbn, surfmaps_tbn_ok );',
		'}',
		'vec2 surfmaps_shift = vec2( surfmaps_uv.x, 1.0 - surfmaps_uv.y ) - vNormalMapUv;',
		'vec2 surfmaps_base_shift = inverse( mat2( normalMapTransform ) ) * surfmaps_shift;',
		...maps.map( ( name ) => {

			const varying = `v${capitalised( name )}Uv`;
			return `vec2 surfmaps_${varying} = ${varying} + mat2( ${name}Transform ) * surfmaps_base_shift;\n#define ${varying} surfmaps_${varying}`;

		} ),
		'vec2 surfmaps_vNormalMapUv = vNormalMapUv + surfmaps_shift;',
		'#define vNormalMapUv surfmaps_vNormalMapUv',
		'#include <map_fragment>',
	].join( '\n' );
	const lights = ShaderChunk.lights_fragment_begin.split( 'RE_Direct( directLight,' )
		.join( 'surfmaps_shadow( directLight );\n\t\tRE_Direct( directLight,' );
	const debug = [
		'#include <dithering_fragment>',
		'if ( surfmaps_debug == 1 ) gl_FragColor = vec4( surfmaps_uv, surfmaps_depth, g_fetches );',
		'if ( surfmaps_debug == 2 ) gl_FragColor = vec4( surfmaps_entry_uv, g_converged, - surfmaps_part );',
		'if ( surfmaps_debug == 3 ) gl_FragColor = vec4( g_view_t, 1.0 );',
		`if ( surfmaps_debug == 4 ) gl_FragColor = vec4( ${maps.includes( 'map' ) ? 'vMapUv' : 'vec2( 0.0 )'}, 0.0, 1.0 );`,
	].join( '\n' );
	source = replaceOnce( source, 'void main() {', pars + '\nvoid main() {' );
	source = replaceOnce( source, '#include <map_fragment>', trace );
	source = replaceOnce( source, '#include <normal_fragment_maps>', 'normal = surfmaps_normal;' );
	source = replaceOnce( source, '#include <lights_fragment_begin>', lights );
	return replaceOnce( source, '#include <dithering_fragment>', debug );

}
